# rotorlab_add_plugin(<target> <sources>...) for plugins built against an installed rotorlab
# (find_package(rotorlab)). A dlopen-only MODULE library lib<target>.so, compiled like the kernel
# (C++17, hidden visibility, the kernel's -march through rotorlab::kernel) so that its build
# fingerprint matches; installed into lib/rotorlab/plugins of the install prefix. rotorlab loads it
# from a directory on ROTORLAB_PLUGIN_PATH or from a case's plugins: list.
function(rotorlab_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE rotorlab::kernel)
  set_target_properties(${name} PROPERTIES PREFIX "lib" CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${name} PRIVATE "LINKER:--no-undefined")
  install(TARGETS ${name} LIBRARY DESTINATION lib/rotorlab/plugins)
endfunction()
