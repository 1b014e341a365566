# A user's own project: find_package(kse) and kse_add_behavior(), nothing else from kse.
cmake_minimum_required(VERSION 3.18)
project(kse_consumer LANGUAGES CXX)
find_package(kse 0.1 CONFIG REQUIRED)
set(KSE_NO_HOST ON)
# The skeletons of wumpie's unbound activities are the user's: outside the build tree.
kse_add_behavior(wumpie_bot "${KSE_TEST_MODEL}" wumpus "${KSE_TEST_OUTPUT_DIR}")
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE wumpie_bot)
