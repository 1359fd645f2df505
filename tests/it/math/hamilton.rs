//! The Hamilton product and the inverse, for non-unit quaternions too, against glam's
//! `DQuat * DQuat` and nalgebra's `Quaternion` (scalar-first constructor).

use glam::DQuat;
use proptest::prelude::*;

use gimbal::math::quat::{conj, inverse, mul, norm, vector_part};

use super::strategies::{any_quat, unit_quat};
use super::support::{config, from_nalgebra, near, quat_near, to_nalgebra, vec3_near};

proptest! {
    #![proptest_config(config())]

    #[test]
    fn product_matches_glam_and_nalgebra(q in any_quat(), r in any_quat()) {
        let ours = mul(q, r);
        prop_assert!(quat_near(ours, q * r), "{ours} vs glam {}", q * r);
        let na = from_nalgebra(to_nalgebra(q) * to_nalgebra(r));
        prop_assert!(quat_near(ours, na), "{ours} vs nalgebra {na}");
    }

    /// Associative, `|q r| = |q||r|`, `(q r)* = r* q*`; swapping the factors changes only
    /// the cross term: `q r − r q = <2 v × v', 0>`.
    #[test]
    fn product_algebra(q in any_quat(), r in any_quat(), s in any_quat()) {
        prop_assert!(quat_near(mul(mul(q, r), s), mul(q, mul(r, s))));
        prop_assert!(near(norm(mul(q, r)), norm(q) * norm(r)));
        prop_assert!(quat_near(conj(mul(q, r)), mul(conj(r), conj(q))));
        let (qr, rq) = (mul(q, r), mul(r, q));
        prop_assert!(near(qr.w, rq.w));
        let cross = vector_part(q).cross(vector_part(r)) * 2.0;
        prop_assert!(vec3_near(vector_part(qr) - vector_part(rq), cross));
    }

    #[test]
    fn inverse_is_two_sided_and_matches_nalgebra(q in any_quat()) {
        let qi = inverse(q).unwrap();
        prop_assert!(quat_near(mul(q, qi), DQuat::IDENTITY), "q q⁻¹ = {}", mul(q, qi));
        prop_assert!(quat_near(mul(qi, q), DQuat::IDENTITY), "q⁻¹ q = {}", mul(qi, q));
        let na = from_nalgebra(to_nalgebra(q).try_inverse().unwrap());
        prop_assert!(quat_near(qi, na), "{qi} vs nalgebra {na}");
        prop_assert!(quat_near(inverse(qi).unwrap(), q));
    }

    /// For a unit quaternion the inverse is the conjugate (and glam's `inverse`).
    #[test]
    fn unit_inverse_is_the_conjugate(q in unit_quat()) {
        let qi = inverse(q).unwrap();
        prop_assert!(quat_near(qi, conj(q)));
        prop_assert!(quat_near(qi, q.inverse()));
    }
}
