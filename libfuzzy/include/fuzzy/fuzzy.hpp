// SPDX-License-Identifier: MIT
#pragma once

// Everything an embedding program needs, in one include (docs/embedding.md). Code inside the
// library includes the individual headers it uses instead.
//
//     const fuzzy::CompiledEngine engine = fuzzy::load_or_throw("rules/tipper.fcl");
//     const std::size_t service = *engine.find_input("service");   // look names up once
//     fuzzy::Workspace ws{engine};                                   // one per thread
//     std::vector<double> in(engine.input_count()), out(engine.output_count());
//     in[service] = 3.0;
//     fuzzy::evaluate(engine, in, out, ws);                          // noexcept, allocates nothing

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/workspace.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/reload.hpp>
#include <fuzzy/source.hpp>
#include <fuzzy/version.hpp>
