// The oracle's former name, from when it knew only the flat surface (issue 2): kept so that
// code written against it still builds. New code includes fsq/oracle.hpp.
#pragma once

#include "fsq/oracle.hpp"

namespace fsq {
using FlatOracle = Oracle;
}  // namespace fsq
