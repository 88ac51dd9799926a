// SPDX-License-Identifier: MIT
#pragma once

// MATLAB / Octave Fuzzy Inference System files (.fis): [System], [InputN], [OutputN], [Rules].
//
// Parameter orders are MATLAB's and are mapped to the model's named parameters:
//   trimf [a b c]          -> Triangle a b c          trapmf [a b c d] -> Trapezoid a b c d
//   gaussmf [sd mean]      -> Gaussian mean sd        gauss2mf [s1 m1 s2 m2] -> Gauss2 m1 s1 m2 s2
//   gbellmf [a b c]        -> Bell center=c width=a slope=b
//   sigmf [a c]            -> Sigmoid inflection=c slope=a
//   dsigmf [a1 c1 a2 c2]   -> SigmoidDifference left=c1 rising=a1 falling=a2 right=c2 (clamped)
//   psigmf [a1 c1 a2 c2]   -> SigmoidProduct left=c1 rising=a1 falling=a2 right=c2
//   pimf [a b c d]         -> PiShape             smf [a b] -> SShape       zmf [a b] -> ZShape
//   constant [c]           -> Constant            linear [c1 ... cn k] -> Linear over the inputs

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/source.hpp>

#include <optional>
#include <string>

namespace fuzzy::io {

/// Writes a .fis file. A FIS has one set of operators and one defuzzifier for the whole system,
/// flat AND-only or OR-only antecedents over distinct inputs, and MATLAB's shapes only; anything
/// else is a `not-expressible` error in `sink`.
[[nodiscard]] std::string to_fis(const model::Engine& engine, DiagnosticSink& sink);

/// Reads a .fis file; errors are located (file:line:col) in `sink`; nullopt on any error.
[[nodiscard]] std::optional<model::Engine> from_fis(const SourceFile& file, DiagnosticSink& sink);

} // namespace fuzzy::io
