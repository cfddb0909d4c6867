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
target_link_libraries(hillray_cluster PUBLIC hillray_render PRIVATE hillray_platform)
if(HILLRAY_HAVE_MPI)
  # Open MPI binds six more shared libraries at start-up (libmpi, open-rte, open-pal, hwloc,
  # libevent twice), about 1 ms of CPU per process: so hillray_cluster does not link it. The
  # module hillray_mpi holds every MPI call (mpi_module.cpp) and mpi_world.cpp opens it with
  # the first MpiWorld (platform/module_loader.hpp), at the build location compiled in or,
  # installed, in PREFIX/lib/hillray.
  add_library(hillray_mpi MODULE mpi_module.cpp)
  target_include_directories(hillray_mpi PRIVATE ${HILLRAY_INCLUDE_ROOT})
  target_link_libraries(hillray_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(hillray_mpi PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS hillray_mpi LIBRARY DESTINATION ${HILLRAY_MODULE_INSTALL_DIR})
  target_sources(hillray_cluster PRIVATE mpi_world.cpp)
  set_source_files_properties(mpi_world.cpp PROPERTIES COMPILE_DEFINITIONS
    "HILLRAY_MPI_MODULE_PATH=\"$<TARGET_FILE:hillray_mpi>\";HILLRAY_MODULE_INSTALL_DIRECTORY=\"${HILLRAY_MODULE_FROM_BINDIR}\"")
  target_compile_definitions(hillray_cluster PUBLIC HILLRAY_HAVE_MPI=1)
  # Whatever links hillray_cluster can load the module, so building it builds the module.
  add_dependencies(hillray_cluster hillray_mpi)
else()
  target_sources(hillray_cluster PRIVATE mpi_world_absent.cpp)
  target_compile_definitions(hillray_cluster PUBLIC HILLRAY_HAVE_MPI=0)
endif()
