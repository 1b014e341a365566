# A user's project for add_behavior_test.cmake: kse_add_behavior() with or without an OUTPUT_DIR.
cmake_minimum_required(VERSION 3.18)
project(kse_add_behavior_user LANGUAGES CXX)
find_package(kse CONFIG REQUIRED)
set(KSE_NO_HOST ON)
kse_add_behavior(bot "${KSE_TEST_MODEL}" console ${KSE_TEST_OUTPUT_DIR})
