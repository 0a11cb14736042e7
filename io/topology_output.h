// What `fineplan cspace` writes (INTERFACE §4): the topology as JSON, G-Nom in
// Graphviz's DOT language, and a short table for a person.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "cspace/topology.h"

namespace fineplan {

// {"critical_orientations": [{"t", "deg", "kinds", "causes", "slice"}],
//  "cells": [{"interval": [O1, O2], "sample": O, "slice": SLICE}],
//  "states": [{"id", "contacts", "order", "dim", "orientations": [O1, O2],
//              "through_180", "sample": {"x", "y", "x_decimal", "y_decimal",
//              "orientation"}}],
//  "adjacency": [[ID, ID], ...]}
nlohmann::json topology_json(const ContactModel& model, const Topology& topo);

// One JSON object per state (as in topology_json's "states").
nlohmann::json state_json(const ContactModel& model, const Topology& topo, int id);

// G-Nom: one node per state labelled by its contact set, shaped and
// coloured by dimension, in a spring layout (Graphviz neato).
std::string gnom_dot(const ContactModel& model, const Topology& topo);

// Counts per dimension, the critical orientations, the pruning and the time.
std::string topology_table(const ContactModel& model, const Topology& topo);

}  // namespace fineplan
