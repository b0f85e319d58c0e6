//! The math layer (`rotlab::math`): the lecture's worked examples, matrices and drift, property
//! round trips, scipy reference values (hard-coded and live), splines, Euler angles near lock.
//! One test binary for the layer: `cargo test --test math`.

mod lecture;
mod matrix;
mod near_lock;
mod props;
mod scipy;
mod scipy_live;
mod spline;
