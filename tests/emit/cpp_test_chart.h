// A small hand-built chart and profile for emitter tests (no parser needed).
#pragma once

#include <string>
#include <utility>

#include "model/profile.h"
#include "model/statechart.h"
#include "transform/step_plan.h"

namespace kse::testing_chart {

/// `c` with its step plan, as the pipeline's step-plan pass hands the emitter a checked model.
inline Statechart Planned(Statechart c) {
  c.step_plan = PlanSteps(c);
  return c;
}

inline SourceRange At(const std::string& file, int line, int column) {
  return SourceRange{file, {line, column}, {line, column + 1}};
}

inline Expr Name(const std::string& n) {
  Expr e;
  e.kind = Expr::Kind::kName;
  e.path = {n};
  return e;
}

inline Expr Int(const std::string& v) {
  Expr e;
  e.kind = Expr::Kind::kInt;
  e.text = v;
  return e;
}

inline Expr Binary(const std::string& op, Expr a, Expr b) {
  Expr e;
  e.kind = Expr::Kind::kBinary;
  e.op = op;
  e.operands = {std::move(a), std::move(b)};
  return e;
}

/// demo = idle.Work ; Work = step  (with a `go[count < 3]/count += 1` self-loop on Work)
inline Statechart Demo() {
  Statechart c;
  c.name = "demo";
  c.live_file = "models/demo/demo.live";
  c.annotations_file = "models/demo/demo.kse.yaml";
  const SourceRange live = At("demo.live", 1, 8);
  const StateId root = c.AddState(StateKind::kOr, "demo", "0", kNoState, live);
  const StateId start = c.AddState(StateKind::kStart, "start", "0.1", root, live);
  const StateId idle = c.AddState(StateKind::kBasic, "idle", "0.2", root, live);
  const StateId work = c.AddState(StateKind::kOr, "Work", "0.3", root, live);
  const StateId wstart = c.AddState(StateKind::kStart, "start", "0.3.1", work, live);
  const StateId step = c.AddState(StateKind::kBasic, "step", "0.3.2", work, live);
  const StateId wend = c.AddState(StateKind::kEnd, "end", "0.3.3", work, live);
  const StateId end = c.AddState(StateKind::kEnd, "end", "0.4", root, live);
  auto add = [&](StateId s, StateId t) {
    Transition tr;
    tr.source = s;
    tr.target = t;
    tr.origin = live;
    c.transitions.push_back(tr);
    return c.transitions.size() - 1;
  };
  add(start, idle);
  add(idle, work);
  const size_t done = add(work, end);
  const size_t loop = add(work, work);
  add(wstart, step);
  add(step, wend);
  TransExpr g;
  g.guard = Binary(">=", Name("count"), Int("3"));
  c.transitions[done].expr = g;
  c.transitions[done].expr_text = "[count >= 3]";
  c.transitions[done].expr_origin = At("demo.kse.yaml", 6, 3);
  TransExpr l;
  l.event = EventTrigger{"go", {}, false, {}};
  l.guard = Binary("<", Name("count"), Int("3"));
  Action inc;
  inc.kind = Action::Kind::kAssign;
  inc.op = "+=";
  inc.target = Name("count");
  inc.value = Int("1");
  l.actions.push_back(inc);
  c.transitions[loop].expr = l;
  c.transitions[loop].expr_text = "go[count < 3]/count += 1";
  c.transitions[loop].expr_origin = At("demo.kse.yaml", 7, 3);
  c.variables.push_back(Variable{"count", "int", std::string("0"), "steps taken", At("demo.kse.yaml", 3, 3)});
  c.events.push_back(EventDecl{"go", {}, At("demo.kse.yaml", 4, 3)});
  c.step_plan = PlanSteps(c);  // as the annotation stage does on a checked chart
  return c;
}

inline Profile DemoProfile() {
  Profile p;
  p.name = "demo";
  p.description = "a test profile";
  p.instances.push_back(ProfileInstance{"log", "int", false, true, "", "", {}});
  p.activities.push_back(ProfileActivity{"step", "bb.log = 1;", "", {}});
  p.glue.files.push_back(ProfileGlueFile{"demo_glue.cc", "#include \"$behavior_header$\"\n$behavior$ behavior;\n", {}});
  return p;
}

}  // namespace kse::testing_chart
