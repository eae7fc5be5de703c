//! Closed-form reference solutions: the analytical ring of Section 2 (Eqs. 1-22, A.4), the
//! sidewall parameterization of Section 3.3 (Eq. 25), and (in later modules) textbook results
//! the finite elements are verified against.

pub mod cavity;
pub mod parameterization;
pub mod report;
pub mod ring;
pub mod rotating_ring;
pub mod shell_of_revolution;
pub mod sidewall_mass;
pub mod sidewall_membrane;
