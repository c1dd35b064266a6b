# railvib_core: the kernel (study files, plugin host, track FE, vehicle
# multibody, contact, soil). One folder per concept under src/ and
# include/railvib/; new files are picked up without editing this list.
file(GLOB_RECURSE RAILVIB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(railvib_core SHARED ${RAILVIB_CORE_SOURCES})
add_library(railvib::core ALIAS railvib_core)
set_target_properties(railvib_core PROPERTIES OUTPUT_NAME railvib_core EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(railvib_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/plugins/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(railvib_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE railvib_warnings tomlplusplus::tomlplusplus SuiteSparse::KLU ${CMAKE_DL_LIBS})

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in
  ${CMAKE_BINARY_DIR}/generated/include/railvib/version.hpp @ONLY)

install(TARGETS railvib_core EXPORT railvibTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/railvib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_BINARY_DIR}/generated/include/railvib/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/railvib)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/include/railvib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
