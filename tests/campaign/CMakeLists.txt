# Campaigns: plan reading and expansion, the confidence intervals, terrain maps and the files a
# plan's hash covers, and the command through the real executable: bad plans, resume after SIGKILL and SIGTERM, another plan's folder, and (when
# OpenMPI is found) mpirun -np 3 against a single process.
landsite_add_test(campaign_tests plan_test.cpp cli_test.cpp terrain_test.cpp resume_test.cpp
                  landers_test.cpp)
target_link_libraries(campaign_tests PRIVATE landsite_campaign landsite_experiments
                                             nlohmann_json::nlohmann_json fmt::fmt)
# Shapefiles for the fingerprint tests are made by GDAL's own ogr2ogr.
find_program(LANDSITE_OGR2OGR ogr2ogr REQUIRED)
target_compile_definitions(campaign_tests PRIVATE LANDSITE_OGR2OGR="${LANDSITE_OGR2OGR}")
if(LANDSITE_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no deprecated C++ bindings
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(LANDSITE_MPI AND MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(campaign_tests PRIVATE LANDSITE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
