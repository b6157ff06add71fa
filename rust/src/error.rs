//! The one error type of the crate. Every fallible numeric routine returns [`Result`]; the Python
//! bindings map each variant to an exception class of `wheelwear.errors`.

/// Everything that can go wrong in wheelwear's numerics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An input value is out of its physical or mathematical domain.
    #[error("{field} = {value}: {reason}")]
    InvalidInput {
        field: String,
        value: String,
        reason: String,
    },
    /// The adaptive integrator needed a step below the round-off floor at slow time `t` (s).
    #[error("step size underflow at t = {t:e} s (h = {h:e} s): the problem is too stiff or diverging")]
    StepSizeUnderflow { t: f64, h: f64 },
    /// The integrated state stopped being finite at slow time `t` (s).
    #[error("the state is no longer finite at t = {t:e} s: the solution diverged")]
    NonFiniteState { t: f64 },
    /// The integrator used its whole budget of `steps` accepted steps, at slow time `t` (s).
    #[error("step limit of {steps} accepted steps reached at t = {t:e} s")]
    StepLimit { t: f64, steps: usize },
    /// A linear system is singular (or numerically so) where the physics says it must not be.
    #[error("singular system: {what}")]
    SingularSystem { what: String },
    /// An iterative method did not converge.
    #[error("no convergence: {what}")]
    NoConvergence { what: String },
}

/// Shorthand for results carrying [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An [`Error::InvalidInput`] for `field` holding `value`, with the reason it is rejected.
    pub fn invalid(field: impl Into<String>, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        Error::InvalidInput {
            field: field.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

/// Checks that `value` is finite, else an [`Error::InvalidInput`] naming `field`.
pub fn require_finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::invalid(field, value, "must be finite"))
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(field: &str, value: f64) -> Result<f64> {
    require_finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(field, value, "must be positive"))
    }
}

/// Checks that `value` is finite and not negative.
pub fn require_non_negative(field: &str, value: f64) -> Result<f64> {
    require_finite(field, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(field, value, "must not be negative"))
    }
}

/// Checks Poisson's ratio ν ∈ (0, 0.5) (dimensionless), the range of a stable isotropic solid
/// with positive ν.
pub fn require_poisson_ratio(field: &str, nu: f64) -> Result<f64> {
    if !(nu > 0.0 && nu < 0.5) {
        return Err(Error::invalid(field, nu, "Poisson's ratio must lie in (0, 0.5)"));
    }
    Ok(nu)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_field_and_value() {
        let e = require_positive("speed", -1.0).unwrap_err();
        assert_eq!(e.to_string(), "speed = -1: must be positive");
        assert!(require_finite("x", f64::NAN).is_err());
        assert!(require_non_negative("x", 0.0).is_ok());
        assert!(require_positive("x", 0.0).is_err());
        assert!(require_poisson_ratio("nu", 0.3).is_ok());
        for nu in [0.0, 0.5, -0.1, f64::NAN] {
            assert!(require_poisson_ratio("nu", nu).is_err());
        }
    }
}
