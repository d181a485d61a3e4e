//! `assert_approx_eq!`: compares two values within a tolerance and, when they differ,
//! prints both and the difference, as glam's test macros do.

use glam::{DMat4, DQuat, DVec3, DVec4};

/// Values with a distance: the largest absolute difference of any component.
pub trait Approx: std::fmt::Debug {
    /// max |a_i − b_i|.
    fn approx_distance(&self, other: &Self) -> f64;
}

impl Approx for f64 {
    fn approx_distance(&self, other: &Self) -> f64 {
        (self - other).abs()
    }
}

impl Approx for f32 {
    fn approx_distance(&self, other: &Self) -> f64 {
        f64::from((self - other).abs())
    }
}

impl Approx for DVec3 {
    fn approx_distance(&self, other: &Self) -> f64 {
        (*self - *other).abs().max_element()
    }
}

impl Approx for DVec4 {
    fn approx_distance(&self, other: &Self) -> f64 {
        (*self - *other).abs().max_element()
    }
}

impl Approx for DQuat {
    fn approx_distance(&self, other: &Self) -> f64 {
        DVec4::from(*self).approx_distance(&DVec4::from(*other))
    }
}

impl Approx for DMat4 {
    fn approx_distance(&self, other: &Self) -> f64 {
        (0..4)
            .map(|c| self.col(c).approx_distance(&other.col(c)))
            .fold(0.0, f64::max)
    }
}

impl<T: Approx> Approx for [T] {
    fn approx_distance(&self, other: &Self) -> f64 {
        if self.len() != other.len() {
            return f64::INFINITY;
        }
        self.iter()
            .zip(other)
            .map(|(a, b)| a.approx_distance(b))
            .fold(0.0, f64::max)
    }
}

impl<T: Approx, const N: usize> Approx for [T; N] {
    fn approx_distance(&self, other: &Self) -> f64 {
        self[..].approx_distance(&other[..])
    }
}

/// Asserts `max |left − right| ≤ tol`, printing both values and the difference if not.
/// An optional message (format arguments) follows the tolerance.
#[macro_export]
macro_rules! assert_approx_eq {
    ($left:expr, $right:expr, $tol:expr $(,)?) => {
        $crate::assert_approx_eq!($left, $right, $tol, "")
    };
    ($left:expr, $right:expr, $tol:expr, $($msg:tt)+) => {{
        let (left, right, tol) = (&$left, &$right, $tol);
        let d = $crate::common::approx::Approx::approx_distance(left, right);
        assert!(
            d <= tol,
            "assert_approx_eq failed: {}\n  left: {:?}\n right: {:?}\n  diff: {:e} > tolerance {:e}",
            format_args!($($msg)+),
            left,
            right,
            d,
            tol
        );
    }};
}
