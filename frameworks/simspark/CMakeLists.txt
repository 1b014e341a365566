# The SimSpark (RoboCup 3D) framework: network, perception, world model, skills, host, stand-in.
add_library(kse_simspark STATIC
  src/sexp.cc
  src/perception.cc
  src/framing.cc
  src/connection.cc)
target_include_directories(kse_simspark PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(kse_simspark PRIVATE $<BUILD_INTERFACE:kse_warnings>)

if(KSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
