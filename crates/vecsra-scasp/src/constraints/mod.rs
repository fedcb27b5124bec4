//! Constraint stores attached to solver variables: disequality (exclusion sets, §3.4) and
//! CLP(Q) linear constraints over the rationals (§3.9).

pub mod clpq;
