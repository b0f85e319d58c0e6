//! The app (`rotlab::app`): the URL-hash state of every scene, and hostile input at every text
//! entry point (parser, hash getters, CLI, the app's state). `cargo test --test app`.

mod architecture;
mod bad_input;
mod deck;
mod docs;
mod host;
mod layout;
mod state;
mod touch;
