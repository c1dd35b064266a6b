# Integrator plugins (newmark, hht, rk4, dopri5, …): MODULE libraries loaded
# at run time; the core does not link them. Each plugin registers itself in
# RAILVIB_BUILTIN_PLUGINS so that the test targets depend on it.
file(GLOB RAILVIB_INTEGRATOR_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS RAILVIB_INTEGRATOR_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
