# Two generated behaviors in one program: ping and pong (kse build outputs PING_DIR, PONG_DIR),
# exchanging P(sender, receiver, content) messages through one kse::rt::MessageHub.
cmake_minimum_required(VERSION 3.18)
project(kse_messages LANGUAGES CXX)
find_package(kse CONFIG REQUIRED)
set(KSE_NO_HOST ON)
add_subdirectory("${PING_DIR}" ping)
add_subdirectory("${PONG_DIR}" pong)
add_executable(messages main.cc)
target_link_libraries(messages PRIVATE ping_behavior pong_behavior)
