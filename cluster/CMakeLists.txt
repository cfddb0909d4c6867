# One render shared out over many processes (and machines) with MPI: the launch seen from the
# environment, a thin wrapper over the MPI calls hillray makes, the scene's files as one
# message, the tile messages and rank 0's book of which rank holds which tile.
# Knows nothing of the command line; cli/distributed_render.cpp is the protocol's driver.
#
# Built with or without MPI (HILLRAY_HAVE_MPI, top-level CMakeLists.txt): without it
# mpi_world_absent.cpp stands in for mpi_world.cpp and every MpiWorld refuses to start.
add_library(hillray_cluster STATIC
  mpi_launch.cpp
  scene_bundle.cpp
  tile_messages.cpp
  tile_dealer.cpp
)
target_include_directories(hillray_cluster PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_cluster PUBLIC hillray_render)
if(HILLRAY_HAVE_MPI)
  target_sources(hillray_cluster PRIVATE mpi_world.cpp)
  target_link_libraries(hillray_cluster PRIVATE MPI::MPI_CXX)
  target_compile_definitions(hillray_cluster PUBLIC HILLRAY_HAVE_MPI=1)
else()
  target_sources(hillray_cluster PRIVATE mpi_world_absent.cpp)
  target_compile_definitions(hillray_cluster PUBLIC HILLRAY_HAVE_MPI=0)
endif()
