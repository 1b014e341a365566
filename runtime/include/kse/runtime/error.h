// Numbered runtime contracts and the one OnError hook every violation goes through.
#pragma once

#include <cstdint>

namespace kse::rt {

/// Stable contract numbers: the hundreds digit is the module. Never renumber; add at the end.
enum class ErrorId : std::uint16_t {
  kChartInvalid = 100,        // chart: a table row breaks a structural rule (the text says which)
  kChartTooDeep = 101,        // chart: states nested deeper than kMaxDepth
  kLivelock = 200,            // step: more transitions in one step than the microstep bound
  kReentrantStep = 201,       // step: Step/Start/Stop called from inside a guard, action or activity
  kClockWentBackwards = 300,  // time: the clock returned less than before; the engine keeps the old time
  kNegativeTimeout = 301,     // time: TimeoutAction with ms < 0; armed with 0
  kBadTimerId = 302,          // time: a timer id outside 0..timer_count-1; ignored
  kQueueFull = 400,           // event: the event queue is full; the event is dropped
  kBadEventId = 401,          // event: an event id outside 0..event_count-1; dropped
  kNoHub = 500,               // hub: Send on an engine that joined no MessageHub; dropped
  kHubFull = 501,             // hub: too many members or a full outbox; refused
  kDivisionByZero = 600,      // arithmetic: integer `/` or `%` by zero in a guard or action; a / 0 is 0, a % 0 is a
  kDivisionOverflow = 601,    // arithmetic: the lowest integer / -1; the result is the lowest integer
};

/// What went wrong, where. The strings are static or owned by the engine; copy them to keep them.
struct Error {
  const char* module;   // "chart", "step", "time", "event", "hub", "arithmetic"
  ErrorId id;
  const char* machine;  // the chart name, or "" outside a machine
  const char* what;     // one line of detail
};

using ErrorHandler = void (*)(const Error& error, void* user);

/// "livelock", "clock went backwards", ...
const char* ErrorName(ErrorId id);
/// The module of a contract: "chart", "step", "time", "event", "hub" or "arithmetic".
const char* ErrorModule(ErrorId id);

/// Replaces the process-wide handler used by engines without their own (nullptr restores the
/// default, which prints "kse runtime: E200 livelock in wumpie: ..." to stderr). Set it before
/// starting threads.
void SetDefaultErrorHandler(ErrorHandler handler, void* user);

/// Routes one error to the process-wide handler.
void OnError(const Error& error);

}  // namespace kse::rt
