//! The text layer (`rotlab::spec`, `rotlab::cli`): the rotation spec parser and printers, the
//! URL-hash state, and the CLI end to end and in-process. `cargo test --test spec_cli`.

mod cli;
mod cli_batch;
mod cli_interpolate;
mod deck;
mod exercises;
mod hash;
mod rotation;
