# Campaigns: plans of many maps, landers and option sets, run in chunks over threads and, when
# OpenMPI is found, over MPI ranks; resumable output folders (docs/campaigns.md).
find_package(Threads REQUIRED)
option(LANDSITE_MPI "Run campaigns over MPI when OpenMPI is found" ON)
if(LANDSITE_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no deprecated C++ bindings
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(LANDSITE_MPI AND MPI_CXX_FOUND)
  set(landsite_cluster_source cluster_mpi.cpp)
else()
  set(landsite_cluster_source cluster_single.cpp)
endif()
add_library(landsite_campaign STATIC
  plan.cpp plan_json.cpp chunks.cpp store.cpp results.cpp run.cpp
  ${landsite_cluster_source})
target_include_directories(landsite_campaign PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_campaign
  PUBLIC landsite_frontend landsite_experiments landsite_generate landsite_solve landsite_io landsite_gis
         landsite_raster
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
if(LANDSITE_MPI AND MPI_CXX_FOUND)
  target_link_libraries(landsite_campaign PRIVATE MPI::MPI_CXX)
endif()
landsite_configure_target(landsite_campaign)
