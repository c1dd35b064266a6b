# railvib_campaign: a study campaign (`railvib study`): configurations ×
# irregularity samples × sweep values, each run through the library
# (receptance, simulation, free field, analysis), with statistics over the
# samples and the generated report.
file(GLOB_RECURSE RAILVIB_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# MPI (docs/mpi.md): every MPI call is in mpi/mpi_distributor.cpp; without
# it, mpi/mpi_none.cpp says so and a study runs in one process.
find_package(MPI COMPONENTS CXX QUIET)
option(RAILVIB_WITH_MPI "railvib study over MPI ranks (mpirun -np N railvib study ...); ON when MPI is found" ${MPI_CXX_FOUND})
if(RAILVIB_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "RAILVIB_WITH_MPI is ON but no MPI was found (Debian: apt-get install libopenmpi-dev openmpi-bin)")
endif()
if(RAILVIB_WITH_MPI)
  list(APPEND RAILVIB_CAMPAIGN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_distributor.cpp)
else()
  list(APPEND RAILVIB_CAMPAIGN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_none.cpp)
endif()
message(STATUS "railvib: MPI study runs ${RAILVIB_WITH_MPI}")
add_library(railvib_campaign SHARED ${RAILVIB_CAMPAIGN_SOURCES})
add_library(railvib::campaign ALIAS railvib_campaign)
set_target_properties(railvib_campaign PROPERTIES EXPORT_NAME campaign
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(railvib_campaign PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(railvib_campaign PUBLIC railvib_core railvib_analysis railvib_propagation
  PRIVATE railvib_warnings tomlplusplus::tomlplusplus)
if(RAILVIB_WITH_MPI)
  target_link_libraries(railvib_campaign PRIVATE MPI::MPI_CXX)
endif()
install(TARGETS railvib_campaign EXPORT railvibTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/railvib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
