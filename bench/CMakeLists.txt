# Google Benchmark kernels and whole solves.
