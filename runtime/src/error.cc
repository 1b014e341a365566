// The process-wide error handler and the names of the numbered contracts.
#include "kse/runtime/error.h"

#include <cstdio>

namespace kse::rt {
namespace {

void PrintError(const Error& e, void* /*user*/) {
  std::fprintf(stderr, "kse runtime: E%d %s in %s: %s\n", static_cast<int>(e.id), ErrorName(e.id), e.machine,
               e.what);
}

ErrorHandler g_handler = &PrintError;
void* g_user = nullptr;

}  // namespace

const char* ErrorName(ErrorId id) {
  switch (id) {
    case ErrorId::kChartInvalid: return "invalid chart";
    case ErrorId::kChartTooDeep: return "chart too deep";
    case ErrorId::kLivelock: return "livelock";
    case ErrorId::kReentrantStep: return "reentrant call";
    case ErrorId::kClockWentBackwards: return "clock went backwards";
    case ErrorId::kNegativeTimeout: return "negative timeout";
    case ErrorId::kBadTimerId: return "bad timer id";
    case ErrorId::kQueueFull: return "event queue full";
    case ErrorId::kBadEventId: return "bad event id";
    case ErrorId::kNoHub: return "no message hub";
    case ErrorId::kHubFull: return "message hub full";
    case ErrorId::kDivisionByZero: return "division by zero";
    case ErrorId::kDivisionOverflow: return "division overflow";
  }
  return "unknown error";
}

const char* ErrorModule(ErrorId id) {
  switch (static_cast<int>(id) / 100) {
    case 1: return "chart";
    case 2: return "step";
    case 3: return "time";
    case 4: return "event";
    case 5: return "hub";
    case 6: return "arithmetic";
    default: return "?";
  }
}

void SetDefaultErrorHandler(ErrorHandler handler, void* user) {
  g_handler = handler != nullptr ? handler : &PrintError;
  g_user = handler != nullptr ? user : nullptr;
}

void OnError(const Error& error) { g_handler(error, g_user); }

}  // namespace kse::rt
