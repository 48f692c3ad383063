# A campaign over MPI ranks: rank 0 owns the queue of runs and the one results database, every
# rank evaluates runs. Built only when CMake's FindMPI finds MPI (cmake/dependencies.cmake).
add_library(faultbench_cluster mpi_campaign.cc)
add_library(faultbench::cluster ALIAS faultbench_cluster)
target_include_directories(faultbench_cluster PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_cluster PUBLIC faultbench::scenarios PRIVATE MPI::MPI_CXX)
