# Foundation plugins: one folder each, each a MODULE library built with
# railvib_add_plugin(). The core does not link them.
file(GLOB RAILVIB_FOUNDATION_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS RAILVIB_FOUNDATION_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
