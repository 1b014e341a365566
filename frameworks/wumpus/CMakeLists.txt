# The Wumpus World framework: the simulator library, wumpsim with the keyboard agent, tests.
include(${CMAKE_CURRENT_SOURCE_DIR}/wumpus.cmake)

wumpus_add_simulator(wumpsim ${CMAKE_CURRENT_SOURCE_DIR}/keyboard/Agent.cc)
target_link_libraries(wumpsim PRIVATE $<BUILD_INTERFACE:kse_warnings>)

# Installed as a relocatable folder: include(<prefix>/share/kse/frameworks/wumpus/wumpus.cmake).
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
  DESTINATION share/kse/frameworks/wumpus
  PATTERN tests EXCLUDE)

if(KSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
