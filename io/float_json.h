// The float build's topology as JSON (doubles where the exact build writes
// exact numbers; INTERFACE §4 otherwise): what `fineplan-float cspace` prints.
#pragma once

#include <nlohmann/json.hpp>

#include "cspace/topology_diff.h"

namespace fineplan {
// INTERFACE §4 `cspace` with doubles:
// {"arithmetic": "float",
//  "critical_orientations": [{"t": number | "inf", "deg": "DECIMAL", "kinds": [..]}],
//  "cells": [{"interval": [O1, O2], "sample": O, "slice": SLICE}],
//  "states": [{"id", "contacts": [names], "order", "dim", "orientations": [O1, O2], "through_180",
//              "sample": {"x", "y", "orientation": O}}],
//  "adjacency": [[ID, ID], ...]}
// with O = {"t": number | "inf", "deg": "DECIMAL"} (phi = -180 deg, the lower end
// from t = -inf: {"t": "inf", "deg": "-180"}), as cspace/topology_output.cpp;
// critical orientations also carry their "slice", states "through_180".
nlohmann::json float_topology_json(const ContactModel& model, const FloatTopology& topo);

}  // namespace fineplan
