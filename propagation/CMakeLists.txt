# railvib_propagation: the paper's second step, ground forces to the free
# field through the layered soil (frequency domain; FFTs of railvib::analysis).
file(GLOB_RECURSE RAILVIB_PROPAGATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(railvib_propagation SHARED ${RAILVIB_PROPAGATION_SOURCES})
add_library(railvib::propagation ALIAS railvib_propagation)
set_target_properties(railvib_propagation PROPERTIES EXPORT_NAME propagation
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(railvib_propagation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(railvib_propagation PUBLIC railvib_core PRIVATE railvib_analysis railvib_warnings)
install(TARGETS railvib_propagation EXPORT railvibTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/railvib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
