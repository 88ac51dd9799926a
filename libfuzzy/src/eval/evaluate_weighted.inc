// SPDX-License-Identifier: MIT
// The weighted evaluator (CompiledData::weighted). Included by evaluate.cpp inside its anonymous
// namespace, after the general path: it shares that file's inline pieces (slot_membership,
// store_inputs, settle, flat_degree, run_rule, defuzzify_output), so the two paths compute every
// value with the same code.

/// A chain antecedent (WeightedRule::Kind::chain): the values the nodes give.
[[gnu::always_inline]] inline double chain_degree(const detail::WeightedLeaf* leaf, const detail::WeightedLeaf* end,
                                                  const model::Hedge* hedges, const double* m,
                                                  const detail::WeightedRule& r) noexcept {
    const auto hedged = [&](const detail::WeightedLeaf& l) {
        double v = m[l.slot];
        for (std::uint32_t h = l.hedge_begin; h < l.hedge_end; ++h) v = eval::hedge(hedges[h], v);
        return v;
    };
    double v = hedged(*leaf++);
    if (r.op == detail::Node::Op::t_norm) {
        const auto norm = static_cast<model::TNorm>(r.code);
        for (; leaf != end; ++leaf) {
            const double x = hedged(*leaf);
            v = (std::isnan(v) || std::isnan(x)) ? nan_value : eval::t_norm(norm, v, x);
        }
    } else if (r.op == detail::Node::Op::s_norm) {
        const auto norm = static_cast<model::SNorm>(r.code);
        for (; leaf != end; ++leaf) {
            const double x = hedged(*leaf);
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
    case Z::ramp: return eval::inverse::ramp(model::Ramp{c.p0, c.p1}, degree);
    case Z::sigmoid: return eval::inverse::sigmoid(model::Sigmoid{c.p0, c.p1}, degree, c.low, c.high);
    case Z::s_shape: return eval::inverse::s_shape(model::SShape{c.p0, c.p1}, degree, c.height);
    case Z::z_shape: return eval::inverse::z_shape(model::ZShape{c.p0, c.p1}, degree, c.height);
    case Z::concave: return eval::inverse::concave(model::Concave{c.p0, c.p1}, degree, c.height);
    case Z::linear: return eval::shapes::linear(*std::get_if<model::Linear>(c.shape), w.values);
    case Z::function: return checked_function_value(*c.shape, w.values);
    default: return eval::crisp_value(*c.shape, w.values);
    }
}

/// Adds an activated conclusion's degree·z to its output's sums.
[[gnu::always_inline]] inline void fire_weighted(const detail::WeightedConsequent& c, double level,
                                                 detail::WorkspaceData::WeightedSum* sums,
                                                 const detail::WorkspaceData& w) noexcept {
    using Z = detail::WeightedConsequent::Z;
    auto& s = sums[c.output];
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

/// The weighted evaluator: the general path's values for one enabled block whose outputs are all
/// weighted (Takagi-Sugeno or Tsukamoto). Memberships, rule degrees and the activated arrays are
/// written as there; each activated conclusion's degree·z is added to its output's sums as it
/// fires, in the order of the activated array, so the sums are bit-identical (finite constants
/// always, as defuzzify_output adds them: a zero degree adds exactly +0; every other z only at a
/// non-zero degree). An output whose terms read other outputs is finished by defuzzify_output.
/// Returns false, before writing any output, on a NaN input or membership: the general path then
/// runs.
[[gnu::noinline]] bool evaluate_weighted(const detail::CompiledData& d, detail::WorkspaceData& w,
                                         std::span<const double> inputs, std::span<double> outputs) noexcept {
    double* const values = w.values.data();
    if (!store_inputs(d, values, inputs)) return false;
    // Everything read from the tables goes through locals first: the stores into the workspace
    // could alias them as far as the compiler knows, and it would reload them on every iteration.
    const detail::Output* const outs = d.outputs.data();
    const std::size_t output_count = d.outputs.size();
    // NaN while the inputs are fuzzified and the rules run, as on the general path (a Function
    // membership or a weight may read an output).
    std::uint32_t* const count = w.activated_count.data();
    detail::WorkspaceData::WeightedSum* const sums = w.weighted_sums.data();
    for (std::size_t o = 0; o < output_count; ++o) {
        values[model::index(outs[o].variable)] = nan_value;
        count[o] = 0;
        sums[o] = {};
    }
    double* const m = w.memberships.data();
    const std::uint32_t* const term_base = d.term_base.data();
    bool bad = false;
    for (const auto v : d.fuzzified_variables) {
        const double x = values[v];
        for (std::uint32_t slot = term_base[v]; slot < term_base[v + 1]; ++slot) {
            const double mu = slot_membership(d, w, slot, x, false);
            bad |= std::isnan(mu);
            m[slot] = mu;
        }
    }
    if (bad) return false;
    w.nan_membership = false;

    const double threshold = d.fire_threshold();
    const bool carry_hedges = d.fuzzylite_thresholds;
    const std::uint32_t* const leaves = d.rule_leaves.data();
    const detail::WeightedLeaf* const chain_leaves = d.weighted_leaves.data();
    const model::Hedge* const chain_hedges = d.weighted_hedges.data();
    const model::Hedge* const hedges = d.hedges.data();
    const detail::Rule* const rules = d.rules.data();
    const detail::WeightedRule* const weighted_rules = d.weighted_rules.data();
    const detail::WeightedConsequent* const consequents = d.weighted_consequents.data();
    std::uint32_t* const active_term = w.activated_term.data();
    double* const active_degree = w.activated_degree.data();
    double* const degrees = w.rule_degrees.data();
    const std::size_t rule_count = d.rules.size();
    for (std::size_t r = 0; r < rule_count; ++r) {
        const detail::Rule& rule = rules[r];
        const detail::WeightedRule& wr = weighted_rules[r];
        double degree;
        if (wr.kind == detail::WeightedRule::Kind::flat)
            degree = flat_degree(rule.form, m, leaves + rule.leaf_begin, leaves + rule.leaf_end);
        else if (wr.kind == detail::WeightedRule::Kind::chain)
            degree = chain_degree(chain_leaves + wr.leaf_begin, chain_leaves + wr.leaf_end, chain_hedges, m, wr);
        else
            degree = run_rule(d, w, rule);
        if (std::isnan(degree)) degree = 0.0;
        degrees[r] = degree;
        const std::uint32_t c_begin = rule.consequent_begin, c_end = rule.consequent_end;
        if (rule.simple) {
            // Written always, counted when it fires, as in the general path.
            const detail::WeightedConsequent& c = consequents[c_begin];
            const std::uint32_t slot = c.activated_begin + count[c.output];
            active_term[slot] = c.term;
            active_degree[slot] = degree;
            if (!(degree > threshold)) continue;
            ++count[c.output];
            fire_weighted(c, degree, sums, w);
            continue;
        }
        double fired = degree * rule.weight;
        if (rule.weight_variable != no_index) fired *= std::clamp(values[rule.weight_variable], 0.0, 1.0);
        if (!(fired > threshold)) continue;
        // The general path's conclusion loop (fuzzylite carries each conclusion's hedges over to
        // the next; a plain conclusion's level is the running degree times 1).
        double running = fired;
        for (std::uint32_t k = c_begin; k < c_end; ++k) {
            const detail::WeightedConsequent& c = consequents[k];
            double level = carry_hedges ? running : fired;
            if (!c.plain) {
                for (std::uint32_t h = c.hedge_end; h > c.hedge_begin; --h) level = eval::hedge(hedges[h - 1], level);
                running = level;
                level *= c.weight;
                if (c.weight_variable != no_index) level *= std::clamp(values[c.weight_variable], 0.0, 1.0);
            } else {
                running = level;
            }
            const std::uint32_t slot = c.activated_begin + count[c.output]++;
            active_term[slot] = c.term;
            active_degree[slot] = level;
            fire_weighted(c, level, sums, w);
        }
    }

    // defuzzify_output's last step and finish_output, in the general path's order.
    const std::uint8_t* const later = d.weighted_later.data();
    double* const previous = w.previous.data();
    for (const std::uint32_t o : d.weighted_finish) {
        const detail::Output& out = outs[o];
        double value = nan_value;
        if (later[o] != 0) {
            value = defuzzify_output(d, w, o);
        } else if (const auto& s = sums[o]; count[o] != 0 && out.enabled && s.any) {
            value = out.defuzzifier == model::Defuzzifier::weighted_sum ? s.sum
                                                                        : (s.weights == 0.0 ? nan_value : s.sum / s.weights);
        }
        value = settle(out, value, previous[o]);
        values[model::index(out.variable)] = value;
        outputs[o] = value;
        previous[o] = value;
    }
    return true;
}
