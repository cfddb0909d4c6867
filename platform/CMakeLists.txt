# The few operating-system services the other libraries share, each written once: writing a
# file atomically, a temporary directory removed with its contents, running a program, the
# terminal, Ctrl-C as a request to stop, waiting for files to change, memory for large buffers,
# a module of hillray's own opened when first needed.
# Knows nothing of hillray's data; every other library may use it.
add_library(hillray_platform STATIC
  atomic_file.cpp
  regular_file.cpp
  temporary_directory.cpp
  process.cpp
  terminal.cpp
  interrupt.cpp
  file_watcher.cpp
  large_buffer.cpp
  module_loader.cpp
)
target_include_directories(hillray_platform PUBLIC ${HILLRAY_INCLUDE_ROOT})
# module_loader.cpp opens hillray's modules (OpenImageIO, MPI, libchafa) with dlopen.
target_link_libraries(hillray_platform PRIVATE ${CMAKE_DL_LIBS})
