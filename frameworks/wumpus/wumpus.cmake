# wumpus.cmake: the Wumpus World simulator for any CMake project, from the kse tree or a copy.
#
#   include(path/to/wumpus/wumpus.cmake)      # defines the library target wumpus_world
#   wumpus_add_simulator(wumpsim Agent.cc my_behavior.cc
#                        [INCLUDE_DIRS dir...] [LIBRARIES lib...])
#
# wumpus_add_simulator builds the wumpsim program (options, trials, printing) around the
# `Agent` class of the given sources; "Agent.h" is looked up in INCLUDE_DIRS and in the folders
# of the agent sources. Only files under this folder are used, so the folder can be copied.
cmake_minimum_required(VERSION 3.18)

set_property(GLOBAL PROPERTY WUMPUS_FRAMEWORK_DIR "${CMAKE_CURRENT_LIST_DIR}")

set(WUMPUS_WORLD_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/src/Action.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/Location.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/Orientation.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/Percept.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/WumpusWorld.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/world_file.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/simulator.cc)
set(WUMPUS_INCLUDE_DIR ${CMAKE_CURRENT_LIST_DIR}/src)
set(WUMPUS_MAIN_SOURCE ${CMAKE_CURRENT_LIST_DIR}/src/wumpsim.cc)

if(NOT TARGET wumpus_world)
  add_library(wumpus_world STATIC ${WUMPUS_WORLD_SOURCES})
  target_include_directories(wumpus_world PUBLIC ${WUMPUS_INCLUDE_DIR})
  target_compile_features(wumpus_world PUBLIC cxx_std_17)
  if(TARGET kse_warnings)
    target_link_libraries(wumpus_world PRIVATE $<BUILD_INTERFACE:kse_warnings>)
  endif()
endif()

function(wumpus_add_simulator target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "INCLUDE_DIRS;LIBRARIES")
  if(NOT ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "wumpus_add_simulator(${target}): give the agent's sources")
  endif()
  get_property(framework_dir GLOBAL PROPERTY WUMPUS_FRAMEWORK_DIR)
  set(agent_dirs ${ARG_INCLUDE_DIRS})
  foreach(source ${ARG_UNPARSED_ARGUMENTS})
    get_filename_component(source_dir ${source} DIRECTORY)
    if(source_dir STREQUAL "")
      set(source_dir ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
    get_filename_component(source_dir ${source_dir} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND agent_dirs ${source_dir})
  endforeach()
  list(REMOVE_DUPLICATES agent_dirs)
  add_executable(${target} ${framework_dir}/src/wumpsim.cc ${ARG_UNPARSED_ARGUMENTS})
  # The agent's folders come first so that its Agent.h is the one wumpsim.cc includes.
  target_include_directories(${target} BEFORE PRIVATE ${agent_dirs})
  target_link_libraries(${target} PRIVATE wumpus_world ${ARG_LIBRARIES})
endfunction()
