//! Exact dyadic numbers `±m · 2^e` (big integer `m`): the exact stage of the predicates.
//!
//! Every finite `f64` is such a number, and sums, differences and products of them are
//! too, so a polynomial in `f64` inputs evaluates to its exact value here — no rounding,
//! no overflow, no underflow. Only the sign of the result is ever used. The predicates call
//! this stage only when their floating-point filter cannot decide, so speed matters little
//! and the code favours plainness: schoolbook multiplication on 32-bit limbs.

use std::cmp::Ordering;

/// `(−1)^neg · mag · 2^exp`, `mag` in little-endian 32-bit limbs without leading zero limbs
/// (empty for zero).
#[derive(Clone, Debug)]
pub(super) struct Dyadic {
    neg: bool,
    mag: Vec<u32>,
    exp: i64,
}

impl Dyadic {
    /// Zero.
    pub(super) fn zero() -> Dyadic {
        Dyadic {
            neg: false,
            mag: Vec::new(),
            exp: 0,
        }
    }

    /// The exact value of a finite `f64` (a non-finite one, which the callers never pass,
    /// gives zero rather than a panic).
    pub(super) fn from_f64(x: f64) -> Dyadic {
        if !x.is_finite() || x == 0.0 {
            return Dyadic::zero();
        }
        let bits = x.to_bits();
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let frac = bits & ((1u64 << 52) - 1);
        // Subnormals have no implicit leading bit and the exponent of the smallest normal.
        let (m, e) = if biased == 0 {
            (frac, -1074)
        } else {
            (frac | (1u64 << 52), biased - 1075)
        };
        let mut out = Dyadic {
            neg: bits >> 63 == 1,
            mag: vec![m as u32, (m >> 32) as u32],
            exp: e,
        };
        trim(&mut out.mag);
        out
    }

    /// The sign of the value.
    pub(super) fn signum(&self) -> Ordering {
        match (self.mag.is_empty(), self.neg) {
            (true, _) => Ordering::Equal,
            (false, true) => Ordering::Less,
            (false, false) => Ordering::Greater,
        }
    }

    /// `−self`.
    pub(super) fn neg(&self) -> Dyadic {
        let mut out = self.clone();
        if !out.mag.is_empty() {
            out.neg = !out.neg;
        }
        out
    }

    /// `self + other`, exactly.
    pub(super) fn add(&self, other: &Dyadic) -> Dyadic {
        if self.mag.is_empty() {
            return other.clone();
        }
        if other.mag.is_empty() {
            return self.clone();
        }
        // Align both magnitudes to the smaller exponent.
        let exp = self.exp.min(other.exp);
        let a = shl(&self.mag, (self.exp - exp) as u64);
        let b = shl(&other.mag, (other.exp - exp) as u64);
        if self.neg == other.neg {
            return Dyadic {
                neg: self.neg,
                mag: add_mag(&a, &b),
                exp,
            };
        }
        match cmp_mag(&a, &b) {
            Ordering::Equal => Dyadic::zero(),
            Ordering::Greater => Dyadic {
                neg: self.neg,
                mag: sub_mag(&a, &b),
                exp,
            },
            Ordering::Less => Dyadic {
                neg: other.neg,
                mag: sub_mag(&b, &a),
                exp,
            },
        }
    }

    /// `self − other`, exactly.
    pub(super) fn sub(&self, other: &Dyadic) -> Dyadic {
        self.add(&other.neg())
    }

    /// `self · other`, exactly.
    pub(super) fn mul(&self, other: &Dyadic) -> Dyadic {
        if self.mag.is_empty() || other.mag.is_empty() {
            return Dyadic::zero();
        }
        let mut out = vec![0u32; self.mag.len() + other.mag.len()];
        for (i, &x) in self.mag.iter().enumerate() {
            let mut carry = 0u64;
            for (j, &y) in other.mag.iter().enumerate() {
                let t = out[i + j] as u64 + x as u64 * y as u64 + carry;
                out[i + j] = t as u32;
                carry = t >> 32;
            }
            let mut k = i + other.mag.len();
            while carry != 0 {
                let t = out[k] as u64 + carry;
                out[k] = t as u32;
                carry = t >> 32;
                k += 1;
            }
        }
        trim(&mut out);
        Dyadic {
            neg: self.neg != other.neg,
            mag: out,
            exp: self.exp + other.exp,
        }
    }
}

fn trim(mag: &mut Vec<u32>) {
    while mag.last() == Some(&0) {
        mag.pop();
    }
}

/// `mag · 2^k`.
fn shl(mag: &[u32], k: u64) -> Vec<u32> {
    let limbs = (k / 32) as usize;
    let bits = (k % 32) as u32;
    let mut out = vec![0u32; limbs];
    out.reserve(mag.len() + 1);
    if bits == 0 {
        out.extend_from_slice(mag);
    } else {
        let mut carry = 0u32;
        for &x in mag {
            out.push((x << bits) | carry);
            carry = x >> (32 - bits);
        }
        out.push(carry);
    }
    trim(&mut out);
    out
}

fn cmp_mag(a: &[u32], b: &[u32]) -> Ordering {
    a.len()
        .cmp(&b.len())
        .then_with(|| a.iter().rev().cmp(b.iter().rev()))
}

fn add_mag(a: &[u32], b: &[u32]) -> Vec<u32> {
    let (long, short) = if a.len() >= b.len() { (a, b) } else { (b, a) };
    let mut out = Vec::with_capacity(long.len() + 1);
    let mut carry = 0u64;
    for (i, &x) in long.iter().enumerate() {
        let t = x as u64 + short.get(i).copied().unwrap_or(0) as u64 + carry;
        out.push(t as u32);
        carry = t >> 32;
    }
    if carry != 0 {
        out.push(carry as u32);
    }
    out
}

/// `a − b` for `a ≥ b`.
fn sub_mag(a: &[u32], b: &[u32]) -> Vec<u32> {
    let mut out = Vec::with_capacity(a.len());
    let mut borrow = 0i64;
    for (i, &x) in a.iter().enumerate() {
        let mut t = x as i64 - b.get(i).copied().unwrap_or(0) as i64 - borrow;
        borrow = 0;
        if t < 0 {
            t += 1 << 32;
            borrow = 1;
        }
        out.push(t as u32);
    }
    trim(&mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;
    use num_traits::{Signed, Zero};
    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};

    fn rat(x: f64) -> BigRational {
        BigRational::from_float(x).unwrap_or_else(BigRational::zero)
    }

    fn sign_of(r: &BigRational) -> Ordering {
        if r.is_zero() {
            Ordering::Equal
        } else if r.is_positive() {
            Ordering::Greater
        } else {
            Ordering::Less
        }
    }

    /// Values spread over the whole exponent range, with ties and subnormals.
    fn draw(rng: &mut SmallRng) -> f64 {
        match rng.random_range(0..6) {
            0 => 0.0,
            1 => f64::from_bits(rng.random_range(1..1u64 << 52)), // subnormal
            2 => rng.random_range(-1.0..1.0),
            3 => (rng.random_range(-8..8) as f64) * 0.25,
            4 => {
                let e = rng.random_range(-1000..1000);
                rng.random_range(-1.0..1.0) * 2f64.powi(e)
            }
            _ => 1.0 + rng.random_range(-4..4) as f64 * f64::EPSILON,
        }
    }

    #[test]
    fn exact_arithmetic_matches_big_rationals() {
        let mut rng = SmallRng::seed_from_u64(11);
        for _ in 0..20_000 {
            let (x, y, z, w) = (
                draw(&mut rng),
                draw(&mut rng),
                draw(&mut rng),
                draw(&mut rng),
            );
            let (dx, dy, dz, dw) = (
                Dyadic::from_f64(x),
                Dyadic::from_f64(y),
                Dyadic::from_f64(z),
                Dyadic::from_f64(w),
            );
            // x·y − z·w + (x − w), a mix of every operation.
            let d = dx.mul(&dy).sub(&dz.mul(&dw)).add(&dx.sub(&dw));
            let r = rat(x) * rat(y) - rat(z) * rat(w) + (rat(x) - rat(w));
            assert_eq!(d.signum(), sign_of(&r), "{x:e} {y:e} {z:e} {w:e}");
            // And a difference that must cancel exactly.
            let zero = dx.mul(&dy).add(&dz).sub(&dz).sub(&dy.mul(&dx));
            assert_eq!(zero.signum(), Ordering::Equal);
        }
    }

    #[test]
    fn non_finite_input_is_zero_not_a_panic() {
        assert_eq!(Dyadic::from_f64(f64::NAN).signum(), Ordering::Equal);
        assert_eq!(Dyadic::from_f64(f64::INFINITY).signum(), Ordering::Equal);
        assert_eq!(Dyadic::from_f64(-0.0).signum(), Ordering::Equal);
        assert_eq!(Dyadic::from_f64(-5e-324).signum(), Ordering::Less);
    }
}
