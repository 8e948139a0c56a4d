//! Criterion benches of the engine (filled in next).
fn main() {}
