//! Unit tests of the texture module.
