//! Direct time integration of the full sparse system M ü + C u̇ + K u = f(t)
//! with Rayleigh damping C = αM + βK by the generalized-α scheme of
//! [`super::scheme`] (Newmark-β average acceleration, Bathe, "Finite Element
//! Procedures", 2nd ed., Table 9.3, when ρ∞ = 1): the effective stiffness
//! K̂ = w_M M + w_C C + w_K K = (w_K + βw_C)K + (w_M + αw_C)M keeps the
//! pattern of K and M and is factored once; each step costs one sparse
//! solve and two sparse products. This is the reference for the modal methods.

use super::damping::Damping;
use super::history::{
    InitialCondition, LoadHistory, LoadPattern, StrainHistory, gauge_free_entries, sparse_dot,
};
use super::scheme::GeneralizedAlpha;
use crate::error::RingError;
use crate::gauge::Gauge;
use crate::linalg::SparseCholesky;
use crate::model::RingModel;

/// The direct solver with its factored effective stiffness.
#[derive(Debug, Clone)]
pub struct DirectNewmark {
    alpha_per_s: f64,
    beta_s: f64,
    time_step_s: f64,
    scheme: GeneralizedAlpha,
    effective_stiffness: SparseCholesky,
}

impl DirectNewmark {
    /// Factors K̂ for step `time_step_s`, `scheme` and Rayleigh `damping` (a
    /// modal damping ratio has no sparse C and is rejected: use
    /// [`Damping::rayleigh_matching`]).
    pub fn new(
        model: &RingModel,
        damping: &Damping,
        time_step_s: f64,
        scheme: GeneralizedAlpha,
    ) -> Result<Self, RingError> {
        damping.validate()?;
        crate::error::require_positive("time_step_s", time_step_s)?;
        let Damping::Rayleigh {
            alpha_per_s,
            beta_s,
        } = *damping
        else {
            return Err(RingError::InvalidValue {
                field: "damping.ratio (direct method)",
                value: match *damping {
                    Damping::ModalRatio { ratio } => ratio,
                    Damping::Rayleigh { .. } => f64::NAN,
                },
                allowed: "the direct method needs Rayleigh damping (alpha_per_s, beta_s): \
                          a modal damping ratio has no sparse damping matrix"
                    .to_string(),
            });
        };
        let dt = time_step_s;
        let k = &model.system.stiffness;
        let m = &model.system.mass;
        let (w_m, w_c, w_k) = scheme.at_step(dt).effective_weights();
        let effective_stiffness = SparseCholesky::factor_combination(
            k,
            w_k + beta_s * w_c,
            m,
            w_m + alpha_per_s * w_c,
            "Newmark effective stiffness",
        )?;
        Ok(DirectNewmark {
            alpha_per_s,
            beta_s,
            time_step_s: dt,
            scheme,
            effective_stiffness,
        })
    }

    /// Strain history at `gauges` under Σ_p a_p(t) f_p, starting from `initial`
    /// (static equilibrium factors K for u_0 = K⁻¹f(0); rest needs the initial
    /// acceleration M⁻¹f(0), for which M is factored).
    pub fn solve(
        &self,
        model: &RingModel,
        gauges: &[Gauge],
        patterns: &[LoadPattern],
        history: &LoadHistory,
        initial: InitialCondition,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<StrainHistory, RingError> {
        history.validate()?;
        if (history.time_step_s - self.time_step_s).abs() > 1e-12 * self.time_step_s {
            return Err(RingError::InvalidValue {
                field: "load history time_step_s",
                value: history.time_step_s,
                allowed: format!("must equal the factored step {} s", self.time_step_s),
            });
        }
        if history.pattern_count != patterns.len() {
            return Err(RingError::InvalidCount {
                field: "load history pattern count",
                value: history.pattern_count,
                allowed: format!("must equal the number of patterns {}", patterns.len()),
            });
        }
        let dofs = &model.system.dofs;
        let n = model.dof_count();
        let (k, m) = (&model.system.stiffness, &model.system.mass);
        let free_patterns: Vec<Vec<(usize, f64)>> =
            patterns.iter().map(|p| p.free_entries(dofs)).collect();
        let rows: Vec<Vec<(usize, f64)>> =
            gauges.iter().map(|g| gauge_free_entries(g, dofs)).collect();
        let load_into = |amplitudes: &[(usize, f64)], f: &mut [f64]| {
            f.fill(0.0);
            for &(p, a) in amplitudes {
                for &(e, v) in &free_patterns[p] {
                    f[e] += a * v;
                }
            }
        };
        let mut f0 = vec![0.0; n];
        load_into(&history.amplitudes[0], &mut f0);
        let mut v = vec![0.0; n];
        let (mut u, mut a) = match initial {
            InitialCondition::StaticEquilibrium => {
                let mut u = f0.clone();
                model.factor_stiffness()?.solve_in_place(&mut u);
                (u, vec![0.0; n])
            }
            InitialCondition::Rest => {
                let mass_factor = SparseCholesky::factor(m, "mass M")?;
                let mut a = f0.clone();
                mass_factor.solve_in_place(&mut a);
                (vec![0.0; n], a)
            }
        };
        let s = self.scheme.at_step(self.time_step_s);
        let (alpha, beta) = (self.alpha_per_s, self.beta_s);
        let instants = history.amplitudes.len();
        let mut strain = vec![vec![0.0; instants]; gauges.len()];
        let mut record = |step: usize, u: &[f64]| {
            for (s, row) in strain.iter_mut().zip(rows.iter()) {
                s[step] = sparse_dot(row, u);
            }
        };
        record(0, &u);
        let mut previous_load = f0;
        let mut load = vec![0.0; n];
        let mut next = vec![0.0; n];
        let mut predictors = vec![(0.0, 0.0); n];
        let mut mass_part = vec![0.0; n];
        let mut stiffness_part = vec![0.0; n];
        let mut mass_product = vec![0.0; n];
        let mut stiffness_product = vec![0.0; n];
        for (step, amplitudes) in history.amplitudes.iter().enumerate().skip(1) {
            // K̂ u_{n+1} = (1 − α_f) f_{n+1} + α_f f_n + M(r_M + α r_C) + K(r_K + β r_C)
            for i in 0..n {
                predictors[i] = s.predictors(u[i], v[i], a[i]);
                let (r_m, r_c, r_k) = s.right_hand_side_parts((u[i], v[i], a[i]), predictors[i]);
                mass_part[i] = r_m + alpha * r_c;
                stiffness_part[i] = r_k + beta * r_c;
            }
            m.mul_vec(&mass_part, &mut mass_product);
            k.mul_vec(&stiffness_part, &mut stiffness_product);
            load_into(amplitudes, &mut load);
            for i in 0..n {
                next[i] = (1.0 - s.alpha_f) * load[i]
                    + s.alpha_f * previous_load[i]
                    + mass_product[i]
                    + stiffness_product[i];
            }
            self.effective_stiffness.solve_in_place(&mut next);
            for i in 0..n {
                let (a_next, v_next) = s.corrected(next[i], predictors[i]);
                a[i] = a_next;
                v[i] = v_next;
            }
            std::mem::swap(&mut previous_load, &mut load);
            std::mem::swap(&mut u, &mut next);
            record(step, &u);
            if step % 64 == 0 {
                progress(step, instants);
            }
        }
        progress(instants, instants);
        Ok(StrainHistory {
            time_s: history.time_s(),
            strain,
        })
    }
}
