// The check-types analysis: every bound transition expression is typed before any C++ compiler sees it.
#pragma once

#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/statechart.h"

namespace kse {

/// Reports, as errors: unknown variables, members, functions and events (with "did you mean"),
/// type mismatches (`int == bool`), conditions that are not bool, wrong arity or argument types,
/// assignments to read-only framework values, `TimeoutCheck` of a timer no action arms, and
/// variable or field types that are neither built in nor declared by `profile`. `profile` may be
/// null (no framework profile loaded): then only the model's own names exist. Read-only.
void CheckTypes(const Statechart& chart, const Profile* profile, DiagnosticSink& sink);

}  // namespace kse
