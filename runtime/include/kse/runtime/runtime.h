// The whole kse runtime: include this from generated code and hosts.
#pragma once

#include "kse/runtime/chart.h"
#include "kse/runtime/clock.h"
#include "kse/runtime/engine.h"
#include "kse/runtime/error.h"
#include "kse/runtime/event.h"
#include "kse/runtime/machine.h"
#include "kse/runtime/message_hub.h"
#include "kse/runtime/observer.h"
#include "kse/runtime/threaded_runner.h"
