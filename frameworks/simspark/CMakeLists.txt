# The SimSpark (RoboCup 3D) framework: network, perception, world model, skills, host, stand-in.
# Sources are listed once here; profile.yaml's build.sources repeats the library part for
# generated projects.
add_library(kse_simspark STATIC
  src/sexp.cc
  src/perception.cc
  src/framing.cc
  src/connection.cc
  src/world_model.cc
  src/motion_engine.cc
  src/motion_keyframes.cc
  src/motion_poses.cc
  src/motion_walk.cc
  src/agent.cc
  src/team_messages.cc
  src/ball_chaser.cc)
target_include_directories(kse_simspark PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(kse_simspark PRIVATE $<BUILD_INTERFACE:kse_warnings>)

# The agent program with the hand-written ball chaser (a generated behavior replaces it).
add_executable(kse_simspark_agent host/agent_main.cc host/ball_chaser_main.cc)
target_link_libraries(kse_simspark_agent PRIVATE kse_simspark $<BUILD_INTERFACE:kse_warnings>)

# A walk trial for tuning the gait against a real server (stand, walk, report speed and falls).
add_executable(kse_simspark_walk_trial host/walk_trial_main.cc)
target_link_libraries(kse_simspark_walk_trial PRIVATE kse_simspark $<BUILD_INTERFACE:kse_warnings>)

# Sends trainer commands (e.g. `(kickOff Left)`) to a server's monitor port.
add_executable(kse_simspark_trainer host/trainer_main.cc)
target_link_libraries(kse_simspark_trainer PRIVATE kse_simspark $<BUILD_INTERFACE:kse_warnings>)

# The stand-in server for tests.
add_library(kse_simspark_standin_lib STATIC
  standin/standin_commands.cc
  standin/standin_hear.cc
  standin/standin_perception.cc
  standin/standin_physics.cc
  standin/standin_referee.cc
  standin/standin_server.cc)
target_include_directories(kse_simspark_standin_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kse_simspark_standin_lib PUBLIC kse_simspark
  PRIVATE $<BUILD_INTERFACE:kse_warnings>)
add_executable(kse_simspark_standin standin/standin_main.cc)
target_link_libraries(kse_simspark_standin PRIVATE kse_simspark_standin_lib
  $<BUILD_INTERFACE:kse_warnings>)

if(KSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
