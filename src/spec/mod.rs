//! Text forms of rotations and of the URL-hash state.
//!
//! - [`rotation`]: the rotation spec (`wxyz:`, `xyzw:`, `euler:SEQ:`, `euler-rad:SEQ:`,
//!   `axis-angle:`, `rotvec:`, `matrix:`), its parser and printers.
//! - [`hash`]: the URL-hash deep-link state `scene=NAME&key=value&…`.
//! - [`code`]: a rotation as a line of scipy, glam, three.js or Eigen code.
//! - [`deck`]: decks, a lecturer's sequence of views, read from a [`json`] tree.
//!
//! Both never panic on any input. Everything is re-exported here.

pub mod code;
pub mod deck;
pub mod hash;
pub mod json;
pub mod rotation;

pub use hash::*;
pub use rotation::*;
