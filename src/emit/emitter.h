// The one interface every emitter implements (C++ per profile, DOT, JSON, ...).
#pragma once

#include <memory>
#include <string>

#include "emit/output_context.h"
#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/statechart.h"

namespace kse {

/// Reads a checked model and writes files into `out`; never edits the model.
class Emitter {
 public:
  virtual ~Emitter() = default;
  /// Returns false after reporting to `sink` when it cannot generate.
  virtual bool Generate(const Statechart& chart, const Profile& profile, OutputContext& out,
                        DiagnosticSink& sink) const = 0;
};

}  // namespace kse
