# Wheel–rail contact and track irregularity libraries (issue 3). Physics only: Eigen, FFTW.
# Include root is the project root: #include "dynamics_node/core/profiles/S1002Wheel.hpp".

add_library(railcosim_profiles STATIC
  profiles/S1002Wheel.cpp
  profiles/Rail60E1.cpp
  profiles/PointProfile.cpp
  profiles/ProfileCatalog.cpp)
target_include_directories(railcosim_profiles PUBLIC ${PROJECT_SOURCE_DIR})
railcosim_warnings(railcosim_profiles)

add_library(railcosim_contact STATIC
  contact/WheelRailSide.cpp
  contact/ContactGeometry.cpp
  contact/HertzContact.cpp
  contact/KalkerCoefficients.cpp
  contact/LinearCreep.cpp
  contact/ShenHedrickElkins.cpp
  contact/Fastsim.cpp
  contact/Creepage.cpp
  contact/ContactTable.cpp
  contact/ContactTableKey.cpp
  contact/WheelRailContact.cpp)
target_include_directories(railcosim_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_contact PUBLIC railcosim_profiles Eigen3::Eigen PRIVATE Threads::Threads)
railcosim_warnings(railcosim_contact)
# WheelRailContact::evaluate zero-initialises its 2-slot result (360 bytes) 48 times per
# right-hand side; GCC's generic x86-64 tuning clears it with `rep stos`, whose start-up cost was a
# third of the function (docs/performance.md §6). Plain stores instead; same bits.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(contact/WheelRailContact.cpp PROPERTIES
    COMPILE_OPTIONS "-mstringop-strategy=unrolled_loop")
endif()

# The contact table's cache key hashes the sources its numbers come from (ContactTableKey,
# docs/contact.md §3): every source and header of the profiles and of the table's geometry,
# Hertz and Kalker code. A build step regenerates the digest header when one of them changes.
set(_table_sources
  profiles/Profile.hpp profiles/S1002Wheel.hpp profiles/S1002Wheel.cpp profiles/Rail60E1.hpp
  profiles/Rail60E1.cpp profiles/PointProfile.hpp profiles/PointProfile.cpp
  contact/WheelsetTrackParams.hpp contact/SideContact.hpp contact/RootFinding.hpp
  contact/WheelRailSide.hpp contact/WheelRailSide.cpp contact/ContactGeometry.hpp
  contact/ContactGeometry.cpp contact/HertzContact.hpp contact/HertzContact.cpp
  contact/KalkerCoefficients.hpp contact/KalkerCoefficients.cpp contact/ContactTable.hpp
  contact/ContactTable.cpp)
list(TRANSFORM _table_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# Generated under a path from the project root, as every include of the tree is
# (tests/architecture/check_architecture.py lists it among the generated headers).
set(_digest_dir ${CMAKE_BINARY_DIR}/generated)
set(_digest ${_digest_dir}/dynamics_node/core/contact/ContactSourcesDigest.hpp)
add_custom_command(
  OUTPUT ${_digest}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${_digest}" "-DSOURCES=${_table_sources}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/contact/SourcesDigest.cmake
  DEPENDS ${_table_sources} ${CMAKE_CURRENT_SOURCE_DIR}/contact/SourcesDigest.cmake
  COMMENT "Digest of the contact table's sources (its cache key)"
  VERBATIM)
target_sources(railcosim_contact PRIVATE ${_digest})
target_include_directories(railcosim_contact PRIVATE ${_digest_dir})

# FFTW has no CMake config on Debian 12: pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_library(railcosim_track STATIC
  track/IrregularitySpectrum.cpp
  track/ChinaBallastlessSpectrum.cpp
  track/GermanSpectrum.cpp
  track/FftwPlan.cpp
  track/IrregularityGenerator.cpp
  track/WelchPsd.cpp
  track/IrregularitySample.cpp
  track/TrackIrregularity.cpp
  track/TrackReceptance.cpp
  track/MovingTrackSection.cpp
  track/DiscreteSupportTrack.cpp)
target_include_directories(railcosim_track PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_track PUBLIC PkgConfig::FFTW3 Eigen3::Eigen)
railcosim_warnings(railcosim_track)

# Vehicle model (issue 4).
add_subdirectory(vehicle)
