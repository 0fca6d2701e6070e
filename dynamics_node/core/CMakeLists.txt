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
  contact/WheelRailContact.cpp)
target_include_directories(railcosim_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_contact PUBLIC railcosim_profiles Eigen3::Eigen PRIVATE Threads::Threads)
railcosim_warnings(railcosim_contact)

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
