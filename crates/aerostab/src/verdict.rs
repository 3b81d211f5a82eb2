//! The one stability verdict of every method (eigenvalues, Kalviste's criteria, Cn_β,dyn, the
//! weight functions method, a Lyapunov certificate): stable, unstable, or not available.

/// A method's verdict: stable, unstable, or not available (not evaluated: untrimmable, a
/// method that does not apply, or a numerical failure — never a guess).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The method says stable.
    Stable,
    /// The method says unstable.
    Unstable,
    /// Not evaluated.
    NotAvailable,
}

impl Verdict {
    /// `Some(true)` → stable, `Some(false)` → unstable, `None` → not available.
    pub fn of(b: Option<bool>) -> Verdict {
        match b {
            Some(true) => Verdict::Stable,
            Some(false) => Verdict::Unstable,
            None => Verdict::NotAvailable,
        }
    }
    /// The verdict as an optional boolean (the inverse of [`Verdict::of`]).
    pub fn stable(self) -> Option<bool> {
        match self {
            Verdict::Stable => Some(true),
            Verdict::Unstable => Some(false),
            Verdict::NotAvailable => None,
        }
    }
}
