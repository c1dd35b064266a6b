# SPDX-License-Identifier: BSD-3-Clause
# railvib::campaign: a study campaign (`railvib study`): configurations ×
# irregularity samples × sweep values, each run through the library
# (receptance, simulation, free field, analysis), with statistics over the
# samples and the generated report.
# MPI (docs/mpi.md): every MPI call is in mpi/mpi_distributor.cpp; without
# it, mpi/mpi_none.cpp says so and a study runs in one process.
find_package(MPI COMPONENTS CXX QUIET)
option(RAILVIB_WITH_MPI "railvib study over MPI ranks (mpirun -np N railvib study ...); ON when MPI is found" ${MPI_CXX_FOUND})
if(RAILVIB_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "RAILVIB_WITH_MPI is ON but no MPI was found (Debian: apt-get install libopenmpi-dev openmpi-bin)")
endif()
if(RAILVIB_WITH_MPI)
  set(RAILVIB_CAMPAIGN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_distributor.cpp)
else()
  set(RAILVIB_CAMPAIGN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_none.cpp)
endif()
message(STATUS "railvib: MPI study runs ${RAILVIB_WITH_MPI}")
railvib_library(campaign SOURCES ${RAILVIB_CAMPAIGN_SOURCES})
# The campaign file is read through railvib::study (toml++ stays private to it).
target_link_libraries(railvib_campaign PUBLIC railvib_study railvib_soil railvib_analysis railvib_io)
if(RAILVIB_WITH_MPI)
  target_link_libraries(railvib_campaign PRIVATE MPI::MPI_CXX)
endif()
