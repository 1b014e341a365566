// Sends trainer commands to a SimSpark server's monitor port, e.g. `(kickOff Left)` (kse_simspark_trainer).
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "simspark/connection.h"

int main(int argc, char** argv) {
  std::string host = "127.0.0.1";
  int port = 3200;
  int i = 1;
  for (; i + 1 < argc && argv[i][0] == '-' && argv[i][1] == '-'; i += 2) {
    std::string arg = argv[i];
    if (arg == "--host") {
      host = argv[i + 1];
    } else if (arg == "--port") {
      port = std::atoi(argv[i + 1]);
    } else {
      break;
    }
  }
  if (i >= argc || port <= 0) {
    std::cerr << "usage: kse_simspark_trainer [--host H] [--port P] COMMAND...\n"
                 "  e.g. kse_simspark_trainer --port 3200 '(kickOff Left)'\n";
    return 2;
  }
  kse::simspark::Connection trainer;
  std::string error;
  if (!trainer.Connect(host, port, &error)) {
    std::cerr << "kse_simspark_trainer: " << error << "\n";
    return 1;
  }
  for (; i < argc; ++i) {
    if (trainer.Send(argv[i]) != kse::simspark::Connection::Result::kOk) {
      std::cerr << "kse_simspark_trainer: cannot send '" << argv[i] << "'\n";
      return 1;
    }
  }
  // Stay connected briefly: the server reads the command on its next cycle.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return 0;
}
