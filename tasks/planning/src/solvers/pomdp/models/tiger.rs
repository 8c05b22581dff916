//! The Tiger benchmark, read from the crate's `data/tiger.pomdp`.

use crate::solvers::pomdp::parse::parse_pomdp;
use crate::solvers::pomdp::table::TableModel;

/// The text of `data/tiger.pomdp`.
pub const TIGER_POMDP: &str = include_str!("../../../../data/tiger.pomdp");

/// Tiger (discount 0.95): states tiger-left/tiger-right, actions listen/open-left/open-right,
/// observations tiger-left/tiger-right.
pub fn tiger() -> TableModel {
    parse_pomdp(TIGER_POMDP).expect("the bundled tiger.pomdp is valid")
}
