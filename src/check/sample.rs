//! Deterministic random samples of lesson variables: scalars in a range, unit vectors,
//! unit quaternions.

use glam::{DQuat, DVec3};

use crate::expr::{Env, Value};

/// Where a variable's samples come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Domain {
    /// A number uniformly in `[lo, hi]`.
    Scalar { lo: f64, hi: f64 },
    /// A vector with each coordinate uniformly in `[lo, hi]`.
    Vec3 { lo: f64, hi: f64 },
    /// A unit vector, uniform on the sphere.
    UnitVec3,
    /// A unit quaternion, uniform on the 3-sphere.
    UnitQuat,
}

/// A named variable and its domain.
#[derive(Debug, Clone, PartialEq)]
pub struct VarSpec {
    pub name: String,
    pub domain: Domain,
}

impl Domain {
    /// One random value.
    pub fn sample(&self, rng: &mut fastrand::Rng) -> Value {
        match *self {
            Domain::Scalar { lo, hi } => Value::Scalar(lo + (hi - lo) * rng.f64()),
            Domain::Vec3 { lo, hi } => {
                let mut c = || lo + (hi - lo) * rng.f64();
                Value::Vec3(DVec3::new(c(), c(), c()))
            }
            Domain::UnitVec3 => Value::Vec3(unit_vec3(rng)),
            Domain::UnitQuat => {
                // Shoemake's uniform unit quaternion from three uniform numbers.
                let (u1, u2, u3) = (
                    rng.f64(),
                    rng.f64() * std::f64::consts::TAU,
                    rng.f64() * std::f64::consts::TAU,
                );
                let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
                Value::Quat(DQuat::from_xyzw(
                    a * u2.sin(),
                    a * u2.cos(),
                    b * u3.sin(),
                    b * u3.cos(),
                ))
            }
        }
    }

    /// Fixed values worth testing besides the random ones: a scalar range's ends and 0
    /// when inside it; for vectors and quaternions the coordinate axes / identity.
    pub fn fixed(&self) -> Vec<Value> {
        match *self {
            Domain::Scalar { lo, hi } => {
                let mut v = vec![Value::Scalar(lo), Value::Scalar(hi)];
                if lo < 0.0 && hi > 0.0 {
                    v.push(Value::Scalar(0.0));
                }
                v
            }
            Domain::Vec3 { .. } => vec![],
            Domain::UnitVec3 => vec![Value::Vec3(DVec3::X), Value::Vec3(DVec3::Z)],
            Domain::UnitQuat => vec![Value::Quat(DQuat::IDENTITY)],
        }
    }
}

fn unit_vec3(rng: &mut fastrand::Rng) -> DVec3 {
    // Uniform on the sphere: z uniform in [-1, 1], longitude uniform.
    let z = 2.0 * rng.f64() - 1.0;
    let phi = rng.f64() * std::f64::consts::TAU;
    let r = (1.0 - z * z).max(0.0).sqrt();
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// `n` environments: `base` plus every variable sampled, from `seed`. The first few points
/// set one variable to each of its fixed values in turn (the rest random).
pub fn points(base: &Env, vars: &[VarSpec], n: usize, seed: u64) -> Vec<Env> {
    let mut rng = fastrand::Rng::with_seed(seed);
    let mut out = Vec::with_capacity(n);
    let random_env = |rng: &mut fastrand::Rng| {
        let mut env = base.clone();
        for v in vars {
            env.set(v.name.clone(), v.domain.sample(rng));
        }
        env
    };
    for v in vars {
        for value in v.domain.fixed() {
            let mut env = random_env(&mut rng);
            env.set(v.name.clone(), value);
            out.push(env);
        }
    }
    while out.len() < n {
        out.push(random_env(&mut rng));
    }
    out
}

/// `name = value, …` of the sampled variables at one point, for messages.
/// Two points beside `env`, every scalar variable of `vars` moved by ∓1e-6 of its size
/// (both inside its range at an end of it); `None` when no variable is a scalar.
pub fn beside(env: &Env, vars: &[VarSpec]) -> Option<Vec<Env>> {
    let mut out = vec![env.clone(), env.clone()];
    let mut any = false;
    for v in vars {
        let (Domain::Scalar { lo, hi }, Some(Value::Scalar(x))) = (v.domain, env.get(&v.name))
        else {
            continue;
        };
        any = true;
        let step = 1e-6 * 1f64.max(x.abs()).max(hi - lo);
        for (k, sign) in [-1.0, 1.0].into_iter().enumerate() {
            let moved = (x + sign * step).clamp(lo, hi);
            let moved = if moved == x { x - sign * step } else { moved };
            out[k].set(v.name.clone(), Value::Scalar(moved));
        }
    }
    any.then_some(out)
}

pub fn describe_point(env: &Env, vars: &[VarSpec]) -> String {
    describe_point_in(env, vars, &[])
}

/// [`describe_point`], with the scalars named in `degrees` written in degrees, rounded to
/// a hundredth (`θ = -29.07°`): the unit the student turns them in.
pub fn describe_point_in(env: &Env, vars: &[VarSpec], degrees: &[String]) -> String {
    vars.iter()
        .filter_map(|v| {
            env.get(&v.name).map(|x| {
                let shown = match x {
                    Value::Scalar(r) if degrees.contains(&v.name) => {
                        let d = (r.to_degrees() * 100.0).round() / 100.0;
                        format!("{}°", crate::expr::value::fmt_num(d))
                    }
                    _ => x.inline(),
                };
                format!("{} = {shown}", crate::expr::print::display_name(&v.name))
            })
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_deterministic_and_in_domain() {
        let vars = vec![
            VarSpec {
                name: "t".into(),
                domain: Domain::Scalar { lo: -1.0, hi: 2.0 },
            },
            VarSpec {
                name: "a".into(),
                domain: Domain::UnitVec3,
            },
            VarSpec {
                name: "q".into(),
                domain: Domain::UnitQuat,
            },
        ];
        let p1 = points(&Env::new(), &vars, 40, 7);
        let p2 = points(&Env::new(), &vars, 40, 7);
        assert_eq!(p1, p2);
        assert_eq!(p1.len(), 40);
        for env in &p1 {
            let Some(Value::Scalar(t)) = env.get("t") else {
                panic!()
            };
            assert!((-1.0..=2.0).contains(&t));
            let Some(Value::Vec3(a)) = env.get("a") else {
                panic!()
            };
            assert!((a.length() - 1.0).abs() < 1e-12);
            let Some(Value::Quat(q)) = env.get("q") else {
                panic!()
            };
            assert!((q.length() - 1.0).abs() < 1e-12);
        }
        // The fixed values come first: t = -1, 2, 0.
        assert_eq!(p1[0].get("t"), Some(Value::Scalar(-1.0)));
        assert_eq!(p1[2].get("t"), Some(Value::Scalar(0.0)));
        assert_ne!(points(&Env::new(), &vars, 40, 8), p1);
    }
}
