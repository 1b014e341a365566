// Match: the host loop over the mini-RTS; OutcomeMonitor; the runner program's option handling.
#include "match.h"

#include <dlfcn.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace kse {
namespace starcraft {

using BWAPI::Standin::GameEvent;

std::string SummaryHeader() { return "   frame  minerals    gas  workers  idle  supply"; }

std::string FormatSummary(const Summary& s) {
  char line[128];
  std::snprintf(line, sizeof line, "%8d  %8d  %5d  %7d  %4d  %3d/%d", s.frame, s.minerals, s.gas, s.workers,
                s.idle_workers, s.supply_used / 2, s.supply_total / 2);
  return line;
}

Match::Match(const BWAPI::Standin::MiniRtsOptions& options) : rts_(options), previous_(BWAPI::BroodwarPtr) {
  BWAPI::BroodwarPtr = &rts_;
}

Match::~Match() { BWAPI::BroodwarPtr = previous_; }

void Match::Deliver(BWAPI::AIModule& bot) {
  for (const GameEvent& e : rts_.TakeEvents()) {
    switch (e.kind) {
      case GameEvent::Kind::kDiscover: bot.onUnitDiscover(e.unit); break;
      case GameEvent::Kind::kShow: bot.onUnitShow(e.unit); break;
      case GameEvent::Kind::kCreate: bot.onUnitCreate(e.unit); break;
      case GameEvent::Kind::kComplete: bot.onUnitComplete(e.unit); break;
      case GameEvent::Kind::kDestroy: bot.onUnitDestroy(e.unit); break;
    }
  }
}

void Match::Start(BWAPI::AIModule& bot) {
  bot.onStart();
  Deliver(bot);
  bot.onFrame();
}

void Match::Step(BWAPI::AIModule& bot) {
  rts_.Step();
  Deliver(bot);
  bot.onFrame();
}

void Match::End(BWAPI::AIModule& bot, bool is_winner) { bot.onEnd(is_winner); }

Summary Match::Summarize() const {
  Summary s;
  BWAPI::Player self = rts_.self();
  s.frame = rts_.getFrameCount();
  s.minerals = self->minerals();
  s.gas = self->gas();
  s.gathered_minerals = self->gatheredMinerals();
  s.supply_used = self->supplyUsed();
  s.supply_total = self->supplyTotal();
  for (BWAPI::Unit u : self->getUnits()) {
    if (!u->getType().isWorker() || !u->isCompleted()) continue;
    ++s.workers;
    if (u->isIdle()) ++s.idle_workers;
  }
  return s;
}

void OutcomeMonitor::Observe(const BWAPI::Game& game) {
  BWAPI::Player self = game.self();
  int workers = 0;
  for (BWAPI::Unit u : self->getUnits()) {
    if (!u->getType().isWorker() || !u->isCompleted()) continue;
    ++workers;
    int& run = idle_run_[u->getID()];
    run = u->isIdle() ? run + 1 : 0;
    if (run > longest_idle_) longest_idle_ = run;
  }
  if (workers > max_workers_) max_workers_ = workers;
  const int need = BWAPI::UnitTypes::Terran_SCV.supplyRequired();
  const bool blocked = self->supplyTotal() < 400 && self->supplyUsed() + need > self->supplyTotal();
  block_run_ = blocked ? block_run_ + 1 : 0;
  if (blocked) ++blocked_frames_;
  if (block_run_ > longest_block_) longest_block_ = block_run_;
}

namespace {

struct HostOptions {
  int frames = 2400;
  int interval = 240;
  const char* module = nullptr;
  bool quiet = false;
  bool timing = false;
  bool text = false;
};

int Usage(const char* argv0, const char* problem) {
  std::fprintf(stderr, "%s: %s\nusage: %s [--frames N] [--interval N] [--module LIB.so] [--quiet] [--timing] [--text]\n",
               argv0, problem, argv0);
  return 2;
}

bool ParseInt(const char* s, int* out) {
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || v < 0 || v > 100000000) return false;
  *out = static_cast<int>(v);
  return true;
}

}  // namespace

int RunHost(int argc, char** argv, BWAPI::AIModule* (*factory)()) {
  HostOptions o;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool has_value = i + 1 < argc;
    if (std::strcmp(a, "--frames") == 0 || std::strcmp(a, "--interval") == 0) {
      if (!has_value) return Usage(argv[0], "missing value after an option");
      if (!ParseInt(argv[++i], a[2] == 'f' ? &o.frames : &o.interval)) return Usage(argv[0], "bad number");
    } else if (std::strcmp(a, "--module") == 0) {
      if (!has_value) return Usage(argv[0], "missing value after --module");
      o.module = argv[++i];
    } else if (std::strcmp(a, "--quiet") == 0) {
      o.quiet = true;
    } else if (std::strcmp(a, "--timing") == 0) {
      o.timing = true;
    } else if (std::strcmp(a, "--text") == 0) {
      o.text = true;
    } else {
      return Usage(argv[0], (std::string("unknown option ") + a).c_str());
    }
  }
  void (*game_init)(BWAPI::Game*) = nullptr;
  void* library = nullptr;
  if (o.module != nullptr) {
    library = dlopen(o.module, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      std::fprintf(stderr, "%s: cannot load %s: %s\n", argv[0], o.module, dlerror());
      return 1;
    }
    factory = reinterpret_cast<BWAPI::AIModule* (*)()>(dlsym(library, "newAIModule"));
    game_init = reinterpret_cast<void (*)(BWAPI::Game*)>(dlsym(library, "gameInit"));
    if (factory == nullptr) {
      std::fprintf(stderr, "%s: %s exports no newAIModule\n", argv[0], o.module);
      return 1;
    }
  }
  if (factory == nullptr) return Usage(argv[0], "no bot linked in; give --module LIB.so");

  int status = 0;
  {
    Match match;
    if (game_init != nullptr) game_init(&match.game());
    std::unique_ptr<BWAPI::AIModule> bot(factory());
    std::printf("kse BWAPI stand-in (a test double for the BWAPI API, not the game): %d frames\n", o.frames);
    if (!o.quiet) std::printf("%s\n%s\n", SummaryHeader().c_str(), FormatSummary(match.Summarize()).c_str());
    OutcomeMonitor monitor;
    const auto begin = std::chrono::steady_clock::now();
    match.Start(*bot);
    monitor.Observe(match.game());
    size_t printed = 0;
    for (int f = 1; f <= o.frames; ++f) {
      match.Step(*bot);
      monitor.Observe(match.game());
      if (!o.quiet && o.interval > 0 && f % o.interval == 0) {
        std::printf("%s\n", FormatSummary(match.Summarize()).c_str());
      }
      if (o.text) {
        for (; printed < match.game().text().size(); ++printed) {
          std::printf("  [%d] %s\n", match.game().getFrameCount(), match.game().text()[printed].c_str());
        }
      }
    }
    match.End(*bot, false);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const Summary end = match.Summarize();
    std::printf("end: frame %d, %d minerals gathered, %d workers (%d idle), supply %d/%d\n", end.frame,
                end.gathered_minerals, end.workers, end.idle_workers, end.supply_used / 2, end.supply_total / 2);
    std::printf("outcome: longest idle %d frames, longest supply block %d frames (%d blocked in all)\n",
                monitor.longest_idle(), monitor.longest_supply_block(), monitor.supply_blocked_frames());
    if (o.timing && seconds > 0) std::printf("timing: %.0f frames/s\n", o.frames / seconds);
    bot.reset();
  }
  if (library != nullptr) dlclose(library);
  return status;
}

}  // namespace starcraft
}  // namespace kse
