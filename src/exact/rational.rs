//! TEMPORARY stub until the SqrtSum work lands.
use super::Rational;
use num_traits::One;
pub fn format_rational(q: &Rational) -> String {
    if q.denom().is_one() {
        q.numer().to_string()
    } else {
        format!("{}/{}", q.numer(), q.denom())
    }
}
