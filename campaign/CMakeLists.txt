# railvib_campaign: a study campaign (`railvib study`): configurations ×
# irregularity samples × sweep values, each run through the library
# (receptance, simulation, free field, analysis), with statistics over the
# samples and the generated report.
file(GLOB_RECURSE RAILVIB_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(railvib_campaign SHARED ${RAILVIB_CAMPAIGN_SOURCES})
add_library(railvib::campaign ALIAS railvib_campaign)
set_target_properties(railvib_campaign PROPERTIES EXPORT_NAME campaign
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(railvib_campaign PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(railvib_campaign PUBLIC railvib_core railvib_analysis railvib_propagation
  PRIVATE railvib_warnings tomlplusplus::tomlplusplus)
install(TARGETS railvib_campaign EXPORT railvibTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/railvib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
