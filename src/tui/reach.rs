//! The values a step can show as the student turns its parameters, sampled when the step
//! opens, so that the layout is sized for the widest of them: `-90.000` appearing where
//! `-9.000` stood never widens the values panel and moves the wireframe beside it.

use super::matrix_view::text_widths;
use crate::expr::eval;
use crate::lesson::context::param_env;
use crate::lesson::course::Course;
use crate::lesson::schema::{Param, Step};

/// Parameters beyond which the corners of their ranges are not all tried (2^6 = 64).
const MAX_CORNER_PARAMS: usize = 6;
/// Values tried per parameter in its sweep.
const MAX_SWEEP: usize = 64;

/// The values the coarse step key reaches from `start`, up to `max` and down to `min`.
fn sweep(p: &Param, start: f64) -> Vec<f64> {
    let mut out = vec![p.min, p.max];
    if p.step > 0.0 && p.step.is_finite() {
        for dir in [1.0, -1.0] {
            let mut v = start;
            for _ in 0..MAX_SWEEP / 2 {
                let next = (v + dir * p.step).clamp(p.min, p.max);
                if next == v {
                    break;
                }
                v = next;
                out.push(v);
            }
        }
    }
    out
}

/// Where the step's values are sampled: each turned parameter swept over the values its
/// key reaches (the others at `start`), and every corner of the turned parameters' ranges.
pub fn points(params: &[Param], start: &[f64], turned: &[usize]) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    for &i in turned {
        let (Some(p), Some(&from)) = (params.get(i), start.get(i)) else {
            continue;
        };
        for v in sweep(p, from) {
            let mut at = start.to_vec();
            at[i] = v;
            out.push(at);
        }
    }
    let corners: Vec<usize> = turned
        .iter()
        .copied()
        .filter(|&i| i < params.len() && i < start.len())
        .take(MAX_CORNER_PARAMS)
        .collect();
    for mask in 0..1usize << corners.len() {
        let mut at = start.to_vec();
        for (bit, &i) in corners.iter().enumerate() {
            at[i] = if mask & (1 << bit) == 0 {
                params[i].min
            } else {
                params[i].max
            };
        }
        out.push(at);
    }
    out
}

/// For each of the step's `show` values, the widest each of its entries gets (see
/// `text_widths`) over the points where it evaluates.
pub fn widths(course: &Course, step: &Step, points: &[Vec<f64>]) -> Vec<Vec<usize>> {
    let Ok(defs) = &course.defs else {
        return Vec::new();
    };
    let params = &course.lesson.params;
    let envs: Vec<_> = points.iter().map(|at| param_env(params, at)).collect();
    step.show
        .iter()
        .map(|s| {
            let mut widest: Vec<usize> = Vec::new();
            let Ok(expr) = defs.formula(&s.expr) else {
                return widest;
            };
            for env in &envs {
                let Ok(v) = eval(&expr, env) else { continue };
                let w = text_widths(&v);
                if widest.len() < w.len() {
                    widest.resize(w.len(), 0);
                }
                for (m, w) in widest.iter_mut().zip(w) {
                    *m = (*m).max(w);
                }
            }
            widest
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn param(min: f64, max: f64, step: f64) -> Param {
        Param {
            name: "t".into(),
            label: None,
            value: 0.0,
            min,
            max,
            step,
            fine_step: None,
            unit: Default::default(),
            small_angles: false,
        }
    }

    #[test]
    fn a_sweep_reaches_every_coarse_value_and_both_ends() {
        let mut v = sweep(&param(-2.0, 2.0, 1.5), 0.5);
        v.sort_by(f64::total_cmp);
        v.dedup();
        assert_eq!(v, vec![-2.0, -1.0, 2.0]);
        assert_eq!(sweep(&param(0.0, 1.0, 0.0), 0.5), vec![0.0, 1.0]);
    }

    #[test]
    fn points_cover_sweeps_and_corners() {
        let params = [param(-1.0, 1.0, 1.0), param(0.0, 10.0, 5.0)];
        let pts = points(&params, &[0.0, 5.0], &[0, 1]);
        for corner in [[-1.0, 0.0], [1.0, 0.0], [-1.0, 10.0], [1.0, 10.0]] {
            assert!(pts.contains(&corner.to_vec()), "{corner:?}");
        }
        assert!(pts.contains(&vec![0.0, 10.0]) && pts.contains(&vec![1.0, 5.0]));
        // A param the step does not turn stays where it is.
        assert!(
            points(&params, &[0.0, 5.0], &[0])
                .iter()
                .all(|p| p[1] == 5.0)
        );
    }
}
