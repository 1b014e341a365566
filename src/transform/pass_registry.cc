// The pass table is constexpr in the header; this file gives the library its translation unit.
#include "transform/pass_registry.h"
