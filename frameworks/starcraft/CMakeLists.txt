# StarCraft: Brood War through BWAPI 4.x: the API stand-in (a test double), its runner, economy helpers, tests.

# The stand-in for the BWAPI 4.x subset bots use, over a deterministic mini-RTS (see README.md).
add_library(kse_bwapi_standin STATIC
  bwapi/src/filters.cc
  bwapi/src/game.cc
  bwapi/src/mini_rts.cc
  bwapi/src/player.cc
  bwapi/src/unit.cc
  bwapi/src/unit_type.cc
  bwapi/src/unitset.cc)
target_include_directories(kse_bwapi_standin
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bwapi/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bwapi/src)
set_target_properties(kse_bwapi_standin PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(kse_bwapi_standin PRIVATE $<BUILD_INTERFACE:kse_warnings>)

# Header-only economy helpers (public BWAPI API only) for bots and generated glue.
add_library(kse_starcraft_economy INTERFACE)
target_include_directories(kse_starcraft_economy INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The host loop (Match), outcome monitor and runner main, shared by the programs below and the tests.
add_library(kse_bwapi_host STATIC runner/match.cc)
target_include_directories(kse_bwapi_host PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/runner ${CMAKE_CURRENT_SOURCE_DIR}/bwapi/src)
target_link_libraries(kse_bwapi_host PUBLIC kse_bwapi_standin ${CMAKE_DL_LIBS} PRIVATE $<BUILD_INTERFACE:kse_warnings>)

# main() for a host with the bot linked in (the bot defines newAIModule).
add_library(kse_bwapi_host_main STATIC runner/host_main.cc)
target_link_libraries(kse_bwapi_host_main PUBLIC kse_bwapi_host PRIVATE $<BUILD_INTERFACE:kse_warnings>)

# Runs a bot module: bwapi_standin_run --module libbot.so
add_executable(bwapi_standin_run runner/standin_run.cc)
target_link_libraries(bwapi_standin_run PRIVATE kse_bwapi_host $<BUILD_INTERFACE:kse_warnings>)

if(KSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
