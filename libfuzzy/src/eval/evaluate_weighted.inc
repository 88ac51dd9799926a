// SPDX-License-Identifier: MIT
// The weighted evaluator (CompiledData::weighted). Included by evaluate.cpp inside its anonymous
// namespace, after the general path: it shares that file's inline pieces (slot_membership,
// store_inputs, settle, flat_degree, run_rule, defuzzify_output), so the two paths compute every
// value with the same code.

/// eval::hedge with the hedges of the corpus tested first: a compare instead of the switch's jump
/// (the same formula, constant-folded).
[[gnu::always_inline]] inline double weighted_hedge(model::Hedge h, double v) noexcept {
    if (h == model::Hedge::very) return eval::hedge(model::Hedge::very, v);
    if (h == model::Hedge::extremely) return eval::hedge(model::Hedge::extremely, v);
    return eval::hedge(h, v);
}

/// A chain antecedent (WeightedRule::Kind::chain) over its leaves' membership slots (the hedged
/// ones computed before the rules): the values the nodes give.
[[gnu::always_inline]] inline double chain_degree(const std::uint32_t* slot, const std::uint32_t* end, const double* m,
                                                  const detail::WeightedRule& r) noexcept {
    double v = m[*slot++];
    if (r.op == detail::Node::Op::t_norm) {
        const auto norm = static_cast<model::TNorm>(r.code);
        for (; slot != end; ++slot) {
            const double x = m[*slot];
            v = (std::isnan(v) || std::isnan(x)) ? nan_value : eval::t_norm(norm, v, x);
        }
    } else if (r.op == detail::Node::Op::s_norm) {
        const auto norm = static_cast<model::SNorm>(r.code);
        for (; slot != end; ++slot) {
            const double x = m[*slot];
            v = (std::isnan(v) || std::isnan(x)) ? nan_value : eval::s_norm(norm, v, x);
        }
    }
    return v;
}

/// The crisp value of an activated conclusion's term at a non-zero degree, as defuzzify_output
/// computes it (the same formulas; Tsukamoto's inverses with the parameters copied at compile time).
[[gnu::always_inline]] inline double weighted_z(const detail::WeightedConsequent& c, double degree,
                                                const detail::WorkspaceData& w) noexcept {
    using Z = detail::WeightedConsequent::Z;
    switch (c.z_kind) {
    case Z::ramp: return eval::inverse::ramp_span(c.p0, c.p1, degree);
    case Z::sigmoid: return eval::inverse::sigmoid_prepared(c.p0, c.p1, c.low, c.high, degree);
    case Z::s_shape: return eval::inverse::s_shape(model::SShape{c.p0, c.p1}, degree, c.height);
    case Z::z_shape: return eval::inverse::z_shape(model::ZShape{c.p0, c.p1}, degree, c.height);
    case Z::concave: return eval::inverse::concave(model::Concave{c.p0, c.p1}, degree, c.height);
    case Z::linear: return eval::shapes::linear(*std::get_if<model::Linear>(c.shape), w.values);
    case Z::function: return checked_function_value(c.tape, w.values.data());
    default: return eval::crisp_value(*c.shape, w.values);
    }
}

/// Adds an activated conclusion's degree·z to its output's sums s.
[[gnu::always_inline]] inline void fire_weighted(const detail::WeightedConsequent& c, double level,
                                                 detail::WorkspaceData::WeightedSum& s,
                                                 const detail::WorkspaceData& w) noexcept {
    using Z = detail::WeightedConsequent::Z;
    if (c.z_kind == Z::constant) {
        s.any |= level != 0.0;
        s.sum += level * c.z;
        s.weights += level;
        return;
    }
    if (c.z_kind == Z::later || !(level != 0.0)) return;
    const double z = weighted_z(c, level, w);
    s.any = true;
    s.sum += level * z;
    s.weights += level;
}

/// defuzzify_output for an output whose terms read other outputs (weighted_later): its
/// Takagi-Sugeno branch, which lower_weighted guarantees (weighted average or sum, not Tsukamoto,
/// no merged singletons), on count ≠ 0 activated slots of an enabled output. Out of line: the
/// tapes it runs read the outputs finished before it.
[[gnu::noinline]] double later_value(const detail::CompiledData& d, const detail::WorkspaceData& w, const detail::Output& out,
                                     std::uint32_t count) noexcept {
    return takagi_sugeno_value(d, w, out, count);
}

/// The memberships of an input whose terms are all Bells (x not NaN); whether one is NaN.
[[gnu::always_inline]] inline bool weighted_bell_memberships(const detail::Term* terms, std::uint32_t begin, std::uint32_t end,
                                                             double x, double* m) noexcept {
    bool bad = false;
    for (std::uint32_t slot = begin; slot < end; ++slot) {
        const detail::Term& t = terms[slot];
        const double mu = t.height * eval::shapes::bell(x, t.p[0], t.p[1], t.p[2], static_cast<unsigned>(t.p[3]));
        bad |= std::isnan(mu);
        m[slot] = mu;
    }
    return bad;
}

/// The memberships of an input whose terms are not all Triangles or all Trapezoids (x not NaN):
/// slot_membership's values, the Bells and Gaussians of an input of only those inline; whether one
/// is NaN. Out of line, once per input: evaluate_weighted's own loops compile as without it.
[[gnu::noinline]] bool weighted_other_memberships(const detail::CompiledData& d, const detail::WorkspaceData& w,
                                                  detail::Term::Kind kind, std::uint32_t begin, std::uint32_t end,
                                                  double x, double* m) noexcept {
    const detail::Term* const terms = d.terms.data();
    bool bad = false;
    if (kind == detail::Term::Kind::bell) {
        bad = weighted_bell_memberships(terms, begin, end, x, m);
    } else if (kind == detail::Term::Kind::gaussian) {
        for (std::uint32_t slot = begin; slot < end; ++slot) {
            const detail::Term& t = terms[slot];
            const double mu = t.height * eval::shapes::gauss(x, t.p[0], t.p[1]);
            bad |= std::isnan(mu);
            m[slot] = mu;
        }
    } else {
        for (std::uint32_t slot = begin; slot < end; ++slot) {
            const double mu = slot_membership(d, w, slot, x, false);
            bad |= std::isnan(mu);
            m[slot] = mu;
        }
    }
    return bad;
}

/// A NaN input or membership on the weighted path: the general path instead.
[[gnu::noinline, gnu::cold]] void weighted_fall_back(const detail::CompiledData& d, std::span<const double> inputs,
                                                     std::span<double> outputs, detail::WorkspaceData& w) noexcept {
    evaluate_general(d, w, inputs, outputs);
    std::fill(w.weighted_written.begin(), w.weighted_written.end(), ~std::uint64_t{0}); // every degree written
}

/// The conclusions of an engine on the weighted evaluator's inverse form (weighted_inverse), after
/// its rules wrote their degrees, and its outputs finished: for each output in weighted_finish
/// order, its conclusions in rule order (the order in which the rule-by-rule loop fills its
/// activated slots and adds to its sums), each that fires (degree above the threshold: plain, no
/// weights, so its level is the degree) in its slot, degree·z into Σ degree·z and Σ degree kept in
/// locals; then defuzzify_output's last step and finish_output as in evaluate_weighted (a
/// conclusion fired exactly when the count is not 0). One loop per run of one inverse kind.
[[gnu::always_inline]] inline void finish_inverses(const detail::CompiledData& d, detail::WorkspaceData& w, double threshold,
                                                   std::span<double> outputs) noexcept {
    using Kind = detail::WeightedInverseRun::Kind;
    const double* const degrees = w.rule_degrees.data();
    std::uint32_t* const active_term = w.activated_term.data();
    double* const active_degree = w.activated_degree.data();
    std::uint32_t* const count = w.activated_count.data();
    double* const values = w.values.data();
    double* const previous = w.previous.data();
    const detail::Output* const outs = d.outputs.data();
    const detail::WeightedInverse* const inverses = d.weighted_inverses.data();
    const detail::WeightedInverseRun* const runs = d.weighted_inverse_runs.data();
    for (const detail::WeightedInverseOutput& io : d.weighted_inverse_outputs) {
        double sum = 0.0, weights = 0.0;
        std::uint32_t n = 0;
        std::uint32_t* const terms_out = active_term + io.activated_begin;
        double* const degrees_out = active_degree + io.activated_begin;
        const auto fire = [&](const detail::WeightedInverseRun& run, auto z_at) {
            for (const detail::WeightedInverse* c = inverses + run.begin, *const end = inverses + run.end; c != end; ++c) {
                const double fired = degrees[c->rule];
                if (!(fired > threshold)) continue;
                terms_out[n] = c->term;
                degrees_out[n] = fired;
                ++n;
                const double z = z_at(*c, fired);
                sum += fired * z;
                weights += fired;
            }
        };
        for (std::uint32_t k = io.run_begin; k < io.run_end; ++k) {
            const detail::WeightedInverseRun& run = runs[k];
            namespace inv = eval::inverse;
            using C = detail::WeightedInverse;
            switch (run.kind) {
            case Kind::ramp: fire(run, [](const C& c, double g) { return inv::ramp_span(c.p0, c.p1, g); }); break;
            case Kind::sigmoid:
                fire(run, [](const C& c, double g) { return inv::sigmoid_prepared(c.p0, c.p1, c.a, c.b, g); });
                break;
            case Kind::sigmoid_above:
                fire(run, [](const C& c, double g) { return inv::sigmoid_above_macheps(c.p0, c.p1, c.b, g); });
                break;
            case Kind::s_shape:
                fire(run, [](const C& c, double g) { return inv::s_shape(model::SShape{c.p0, c.p1}, g, c.a); });
                break;
            case Kind::z_shape:
                fire(run, [](const C& c, double g) { return inv::z_shape(model::ZShape{c.p0, c.p1}, g, c.a); });
                break;
            case Kind::shape_past:
                fire(run, [](const C& c, double g) {
                    return c.z_shape ? inv::z_shape_past(model::ZShape{c.p0, c.p1}, g, c.a, c.b)
                                     : inv::s_shape_past(model::SShape{c.p0, c.p1}, g, c.a, c.b);
                });
                break;
            case Kind::concave:
                fire(run, [](const C& c, double g) { return inv::concave(model::Concave{c.p0, c.p1}, g, c.a); });
                break;
            default: __builtin_unreachable(); // compile() sets only the kinds above
            }
        }
        const std::uint32_t o = io.output;
        count[o] = n;
        double value = nan_value;
        if (io.mode != 0 && n != 0) value = io.mode == 2 ? sum : (weights == 0.0 ? nan_value : sum / weights);
        // settle, which keeps a number when there is no LOCK-RANGE.
        if (std::isnan(value) || io.lock_range) value = settle(outs[o], value, previous[o]);
        values[io.variable] = value;
        outputs[o] = value;
        previous[o] = value;
    }
}

/// evaluate_weighted<true> for an engine with weighted_inverse_leaves: the inputs, their
/// memberships (the Bells of an input of only Bells inline, the other inputs as
/// weighted_other_memberships computes them), each rule's degree its leaf's membership (what
/// flat_degree gives for one leaf), then finish_inverses. Its own function, small: the rule loop
/// and its tables, which these engines do not need, cost evaluate_weighted<true> ≈ 100
/// instructions of set-up and register spills.
[[gnu::noinline]] void evaluate_inverse_leaves(const detail::CompiledData& d, std::span<const double> inputs,
                                               std::span<double> outputs, detail::WorkspaceData& w) noexcept {
    double* const values = w.values.data();
    if (!store_inputs(d, values, inputs)) return weighted_fall_back(d, inputs, outputs, w);
    // NaN while the inputs are fuzzified, as on the general path, when a term could read them.
    if (d.weighted_inverse_inputs_read)
        for (const detail::Output& out : d.outputs) values[model::index(out.variable)] = nan_value;
    double* const m = w.memberships.data();
    const std::uint32_t* const term_base = d.term_base.data();
    const detail::Term* const terms = d.terms.data();
    bool bad = false;
    const std::size_t fuzzified_count = d.fuzzified_variables.size();
    for (std::size_t i = 0; i < fuzzified_count; ++i) {
        const std::uint32_t v = d.fuzzified_variables[i];
        const double x = values[v];
        const std::uint32_t begin = term_base[v], end = term_base[v + 1];
        if (d.weighted_input_kinds[i] != detail::Term::Kind::bell) {
            bad |= weighted_other_memberships(d, w, d.weighted_input_kinds[i], begin, end, x, m);
            continue;
        }
        // Bells sharing a whole exponent: shapes::bell with that constant (whole_power's case),
        // never NaN (weighted_inverse_bell_whole).
        const auto bells = [&](auto whole) {
            for (std::uint32_t slot = begin; slot < end; ++slot) {
                const detail::Term& t = terms[slot];
                m[slot] = t.height * eval::shapes::bell(x, t.p[0], t.p[1], t.p[2], decltype(whole)::value);
            }
        };
        switch (d.weighted_inverse_bell_whole[i]) {
        case 2: bells(std::integral_constant<unsigned, 2>{}); break;
        case 4: bells(std::integral_constant<unsigned, 4>{}); break;
        case 6: bells(std::integral_constant<unsigned, 6>{}); break;
        case 8: bells(std::integral_constant<unsigned, 8>{}); break;
        default: bad |= weighted_bell_memberships(terms, begin, end, x, m); break;
        }
    }
    if (bad) return weighted_fall_back(d, inputs, outputs, w);
    w.nan_membership = false;
    const std::uint32_t* const leaf = d.weighted_inverse_leaves.data();
    double* const degrees = w.rule_degrees.data();
    for (std::size_t r = 0, n = d.weighted_inverse_leaves.size(); r < n; ++r) degrees[r] = m[leaf[r]];
    finish_inverses(d, w, d.fire_threshold(), outputs);
}

/// The weighted evaluator: the general path's values for one enabled block whose outputs are all
/// weighted (Takagi-Sugeno or Tsukamoto). Memberships, rule degrees and the activated arrays are
/// written as there; each activated conclusion's degree·z is added to its output's sums as it
/// fires, in the order of the activated array, so the sums are bit-identical (finite constants
/// always, as defuzzify_output adds them: a zero degree adds exactly +0; every other z only at a
/// non-zero degree). An output whose terms read other outputs is finished by defuzzify_output.
/// On a NaN input or membership it runs the general path instead, before writing any output.
/// (The parameters in evaluate()'s order: its tail call moves no registers.) Inverses: the engine
/// is weighted_inverse; its rules only write their degrees, and finish_inverses does the rest.
template <bool Inverses>
[[gnu::noinline]] void evaluate_weighted(const detail::CompiledData& d, std::span<const double> inputs,
                                         std::span<double> outputs, detail::WorkspaceData& w) noexcept {
    double* const values = w.values.data();
    if (!store_inputs(d, values, inputs)) return weighted_fall_back(d, inputs, outputs, w);
    // Everything read from the tables goes through locals first: the stores into the workspace
    // could alias them as far as the compiler knows, and it would reload them on every iteration.
    const detail::Output* const outs = d.outputs.data();
    const std::size_t output_count = d.outputs.size();
    // NaN while the inputs are fuzzified and the rules run, as on the general path (a Function
    // membership or a weight may read an output).
    detail::WorkspaceData::WeightedSum* const sums = w.weighted_sums.data();
    // (The sums are all zero here: the finishing loop below clears each after reading it, and a
    // fallback to the general path happens before any is touched.)
    // (Not on the inverse form when no input term reads a variable: nothing reads them before
    // finish_inverses writes every output's.)
    if (!Inverses || d.weighted_inverse_inputs_read)
        for (std::size_t o = 0; o < output_count; ++o) values[model::index(outs[o].variable)] = nan_value;
    double* const m = w.memberships.data();
    const std::uint32_t* const term_base = d.term_base.data();
    const detail::Term* const terms = d.terms.data();
    bool bad = false;
    // weighted_fused_guards: the rules that a zero membership of a Triangle or Trapezoid input
    // skips, and whether one of those inputs is ±0 (see below).
    const std::uint64_t* const slot_skips = d.weighted_slot_skips.data();
    const std::uint8_t* const unit_inputs = d.weighted_unit_inputs.data();
    std::uint64_t zero_skips = 0;
    bool zero_unit_input = false;
    const std::size_t fuzzified_count = d.fuzzified_variables.size();
    for (std::size_t i = 0; i < fuzzified_count; ++i) {
        const std::uint32_t v = d.fuzzified_variables[i];
        const double x = values[v];
        const std::uint32_t begin = term_base[v], end = term_base[v + 1];
        // slot_membership's formulas, without its switch when every term is of one kind.
        using Kind = detail::Term::Kind;
        switch (d.weighted_input_kinds[i]) {
        case Kind::triangle:
            zero_unit_input |= x == 0.0;
            if (unit_inputs[i] != 0) {
                // Every term a unit membership (height in [+0, 1]): outside [a, c] height·0 is +0.
                for (std::uint32_t slot = begin; slot < end; ++slot) {
                    const detail::Term& t = terms[slot];
                    if (x < t.p[0] || x > t.p[2]) {
                        m[slot] = 0.0;
                        zero_skips |= slot_skips[slot];
                        continue;
                    }
                    // No NaN: (x − a)/(b − a) and (c − x)/(c − b) in [0, 1] (no overflow, compile.cpp).
                    const double mu = t.height * eval::shapes::triangle(model::Triangle{t.p[0], t.p[1], t.p[2]}, x);
                    m[slot] = mu;
                    zero_skips |= mu == 0.0 ? slot_skips[slot] : 0u;
                }
                break;
            }
            for (std::uint32_t slot = begin; slot < end; ++slot) {
                const detail::Term& t = terms[slot];
                const double mu = t.height * eval::shapes::triangle(model::Triangle{t.p[0], t.p[1], t.p[2]}, x);
                bad |= std::isnan(mu);
                m[slot] = mu;
                zero_skips |= mu == 0.0 ? slot_skips[slot] : 0u;
            }
            break;
        case Kind::trapezoid:
            zero_unit_input |= x == 0.0;
            if (unit_inputs[i] != 0) {
                // As for Triangles: outside [a, d] height·0 is +0.
                for (std::uint32_t slot = begin; slot < end; ++slot) {
                    const detail::Term& t = terms[slot];
                    if (x < t.p[0] || x > t.p[3]) {
                        m[slot] = 0.0;
                        zero_skips |= slot_skips[slot];
                        continue;
                    }
                    const double mu =
                        t.height * eval::shapes::trapezoid(model::Trapezoid{t.p[0], t.p[1], t.p[2], t.p[3]}, x);
                    m[slot] = mu;
                    zero_skips |= mu == 0.0 ? slot_skips[slot] : 0u;
                }
                break;
            }
            for (std::uint32_t slot = begin; slot < end; ++slot) {
                const detail::Term& t = terms[slot];
                const double mu =
                    t.height * eval::shapes::trapezoid(model::Trapezoid{t.p[0], t.p[1], t.p[2], t.p[3]}, x);
                bad |= std::isnan(mu);
                m[slot] = mu;
                zero_skips |= mu == 0.0 ? slot_skips[slot] : 0u;
            }
            break;
        default:
            // (Inline only here: in the other instance the Bells' loop moved the register
            // allocation of the engines without Bells, round 3.)
            if constexpr (Inverses) {
                if (d.weighted_input_kinds[i] == Kind::bell) {
                    bad |= weighted_bell_memberships(terms, begin, end, x, m);
                    break;
                }
            }
            bad |= weighted_other_memberships(d, w, d.weighted_input_kinds[i], begin, end, x, m);
            break;
        }
    }
    if (bad) return weighted_fall_back(d, inputs, outputs, w);
    w.nan_membership = false;
    // The chains' hedged leaves, each once.
    const model::Hedge* const chain_hedges = d.weighted_hedges.data();
    double* const hedged = m + d.weighted_hedged_base;
    const detail::WeightedLeaf* const hedged_leaves = d.weighted_hedged.data();
    for (const detail::WeightedHedgeRun& run : d.weighted_hedge_runs) {
        using Kind = detail::WeightedHedgeRun::Kind;
        using model::Hedge;
        switch (run.kind) {
        case Kind::very:
            for (std::uint32_t k = run.begin; k < run.end; ++k) hedged[k] = eval::hedge(Hedge::very, m[hedged_leaves[k].slot]);
            break;
        case Kind::extremely:
            for (std::uint32_t k = run.begin; k < run.end; ++k)
                hedged[k] = eval::hedge(Hedge::extremely, m[hedged_leaves[k].slot]);
            break;
        case Kind::very_very:
            for (std::uint32_t k = run.begin; k < run.end; ++k)
                hedged[k] = eval::hedge(Hedge::very, eval::hedge(Hedge::very, m[hedged_leaves[k].slot]));
            break;
        case Kind::single:
            for (std::uint32_t k = run.begin; k < run.end; ++k) hedged[k] = eval::hedge(run.hedge, m[hedged_leaves[k].slot]);
            break;
        case Kind::any_hedges:
            for (std::uint32_t k = run.begin; k < run.end; ++k) {
                const detail::WeightedLeaf& l = hedged_leaves[k];
                double v = m[l.slot];
                if (!(l.zero_stays && std::bit_cast<std::uint64_t>(v) == 0)) // +0 only: the hedges make −0 +0
                    for (std::uint32_t h = l.hedge_begin; h < l.hedge_end; ++h) v = weighted_hedge(chain_hedges[h], v);
                hedged[k] = v;
            }
            break;
        }
    }
    const double threshold = d.fire_threshold();
    const bool carry_hedges = d.fuzzylite_thresholds;
    const std::uint32_t* const leaves = d.rule_leaves.data();
    const std::uint32_t* const chain_slots = d.weighted_slots.data();
    const model::Hedge* const hedges = d.hedges.data();
    const detail::Rule* const rules = d.rules.data();
    const detail::WeightedRule* const weighted_rules = d.weighted_rules.data();
    const detail::WeightedConsequent* const consequents = d.weighted_consequents.data();
    std::uint32_t* const active_term = w.activated_term.data();
    double* const active_degree = w.activated_degree.data();
    double* const degrees = w.rule_degrees.data();
    // One rule that is not skipped, as the general path runs it.
    const auto run = [&](std::size_t r) {
        const detail::WeightedRule& wr = weighted_rules[r];
        double degree;
        if (wr.kind == detail::WeightedRule::Kind::flat)
            degree = flat_degree(wr.form, m, leaves + wr.leaf_begin, leaves + wr.leaf_end);
        else if (wr.kind == detail::WeightedRule::Kind::chain)
            degree = chain_degree(chain_slots + wr.leaf_begin, chain_slots + wr.leaf_end, m, wr);
        else
            degree = run_rule(d, w, rules[r]);
        if (std::isnan(degree)) degree = 0.0;
        degrees[r] = degree;
        if constexpr (Inverses) return;
        const detail::WeightedConsequent* c = consequents + wr.consequent_begin;
        if (wr.simple) {
            // Written always, counted when it fires, as in the general path.
            auto& s = sums[c->output];
            const std::uint32_t slot = c->activated_begin + s.count;
            active_term[slot] = c->term;
            active_degree[slot] = degree;
            if (!(degree > threshold)) return;
            ++s.count;
            fire_weighted(*c, degree, s, w);
            return;
        }
        double fired = degree;
        if (wr.weighted) {
            const detail::Rule& rule = rules[r];
            fired *= rule.weight;
            if (rule.weight_variable != no_index) fired *= std::clamp(values[rule.weight_variable], 0.0, 1.0);
        }
        if (!(fired > threshold)) return;
        // The general path's conclusion loop: fuzzylite carries each conclusion's hedges over to
        // the next (the running degree); the other dialects hedge each conclusion alone, so their
        // running degree stays `fired`. A plain conclusion's level is the running degree times 1.
        double running = fired;
        const detail::WeightedConsequent* const c_end = consequents + wr.consequent_end;
        if (wr.fast) {
            // Every conclusion plain, to a finite constant, at `fired` (> threshold ≥ 0, so the
            // level is not 0): fire_weighted's constant case.
            for (; c != c_end; ++c) {
                auto& s = sums[c->output];
                const std::uint32_t slot = c->activated_begin + s.count++;
                active_term[slot] = c->term;
                active_degree[slot] = fired;
                s.any = true;
                s.sum += fired * c->z;
                s.weights += fired;
            }
            return;
        }
        if (wr.inverses) {
            // fire_weighted at level `fired` (not 0) for each, without its tests.
            for (; c != c_end; ++c) {
                auto& s = sums[c->output];
                const std::uint32_t slot = c->activated_begin + s.count++;
                active_term[slot] = c->term;
                active_degree[slot] = fired;
                const double z = weighted_z(*c, fired, w);
                s.any = true;
                s.sum += fired * z;
                s.weights += fired;
            }
            return;
        }
        for (; c != c_end; ++c) {
            auto& s = sums[c->output];
            double level = running;
            if (!c->plain) {
                for (std::uint32_t h = c->hedge_end; h > c->hedge_begin; --h) level = weighted_hedge(hedges[h - 1], level);
                if (carry_hedges) running = level;
                level *= c->weight;
                if (c->weight_variable != no_index) level *= std::clamp(values[c->weight_variable], 0.0, 1.0);
            }
            const std::uint32_t slot = c->activated_begin + s.count++;
            active_term[slot] = c->term;
            active_degree[slot] = level;
            fire_weighted(*c, level, s, w);
        }
    };
    // By 64 rules, bit r of a mask rule r: the rules a zero membership skips (compile.cpp,
    // zero_guard), their degree +0 and nothing fired; the others run in rule order.
    const std::size_t chunks = d.weighted_all_rules.size();
    std::uint64_t* const written = w.weighted_written.data();
    const std::uint64_t* const skips = d.weighted_skips.data();
    const std::uint32_t guard_end = d.weighted_guard_end;
    // A zero input can give a −0 membership ((−0 − 0)/(b − a)), for which the guards' argument
    // (every leaf +0 or positive) fails: then every rule runs. Any other input gives no −0. With
    // weighted_fused_guards (one chunk) the masks and the test are from the fuzzification above.
    const bool fused = d.weighted_fused_guards;
    bool zero_input = zero_unit_input;
    if (guard_end != 0 && !fused)
        for (const std::uint32_t v : d.input_variables) zero_input |= values[v] == 0.0;
    for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
        std::uint64_t skipped = 0;
        if (guard_end != 0 && !zero_input) {
            if (fused) {
                skipped = zero_skips;
            } else {
                for (std::uint32_t slot = 0; slot < guard_end; ++slot)
                    if (m[slot] == 0.0) skipped |= skips[slot * chunks + chunk];
            }
            // The skipped rules' degrees to +0 (all bits 0), where the last evaluation may have left
            // another value.
            for (std::uint64_t k = skipped & written[chunk]; k != 0; k &= k - 1)
                degrees[64 * chunk + static_cast<std::size_t>(std::countr_zero(k))] = 0.0;
        }
        const std::uint64_t ran = d.weighted_all_rules[chunk] & ~skipped;
        written[chunk] = ran;
        for (std::uint64_t k = ran; k != 0; k &= k - 1)
            run(64 * chunk + static_cast<std::size_t>(std::countr_zero(k)));
    }

    if constexpr (Inverses) {
        finish_inverses(d, w, threshold, outputs);
        return;
    }
    // defuzzify_output's last step and finish_output, in the general path's order (every output
    // is in weighted_finish once: its activated count is stored there).
    std::uint32_t* const count = w.activated_count.data();
    const std::uint8_t* const later = d.weighted_later.data();
    double* const previous = w.previous.data();
    for (const std::uint32_t o : d.weighted_finish) {
        const detail::Output& out = outs[o];
        const detail::WorkspaceData::WeightedSum s = sums[o];
        sums[o] = {};
        count[o] = s.count;
        double value = nan_value;
        if (later[o] != 0) {
            if (out.enabled && s.count != 0) value = later_value(d, w, out, s.count);
        } else if (out.enabled && s.any) { // any: some conclusion fired, so the count is not 0
            value = out.defuzzifier == model::Defuzzifier::weighted_sum ? s.sum
                                                                        : (s.weights == 0.0 ? nan_value : s.sum / s.weights);
        }
        value = settle(out, value, previous[o]);
        values[model::index(out.variable)] = value;
        outputs[o] = value;
        previous[o] = value;
    }
}
