//! The fuzz target's decoder and invariants (`fuzz/common/gl_calls.rs`) on stable
//! Rust, as CI runs them: over the committed seed corpus (`fuzz/corpus/gl_calls/`),
//! over every input a fuzzing run ever failed on (`fuzz/regressions/gl_calls/`,
//! one file per fixed crash), and over pseudo-random inputs from a fixed seed
//! for a bounded time.
//!
//! Run: `cargo test --release --test fuzz_replay`. `GL_LITE_FUZZ_SECONDS` sets the
//! random phase's time budget (default 10 s; it also stops after 20000 inputs),
//! `GL_LITE_FUZZ_SEED` its seed. A failing random input is written to
//! `target/fuzz-failures/` so that it can be minimized with cargo-fuzz and
//! committed as a regression.
//!
//! The same decoder under libFuzzer (nightly Rust, `cargo install cargo-fuzz`):
//! `cd fuzz && cargo +nightly fuzz run gl_calls corpus/gl_calls -- -max_total_time=300`.
//! libFuzzer aborts on any panic; here a panic hook records panics instead,
//! including those the library catches at its C boundary, and the test fails.

#[path = "../fuzz/common/gl_calls.rs"]
mod gl_calls;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

static PANICS: AtomicUsize = AtomicUsize::new(0);
static LAST_PANIC: Mutex<String> = Mutex::new(String::new());
static SERIAL: Mutex<()> = Mutex::new(());
/// Set while an input runs: the hook then records panics instead of printing them.
static IN_RUN: AtomicBool = AtomicBool::new(false);

fn install_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_RUN.load(Ordering::SeqCst) {
                PANICS.fetch_add(1, Ordering::SeqCst);
                *LAST_PANIC.lock().unwrap_or_else(|e| e.into_inner()) = info.to_string();
            } else {
                default(info);
            }
        }));
    });
}

/// Runs one input; an error names the broken invariant.
fn check(data: &[u8]) -> Result<(), String> {
    install_panic_hook();
    let before = PANICS.load(Ordering::SeqCst);
    IN_RUN.store(true, Ordering::SeqCst);
    let r = std::panic::catch_unwind(|| gl_calls::run(data));
    IN_RUN.store(false, Ordering::SeqCst);
    let panics = PANICS.load(Ordering::SeqCst) - before;
    let last = LAST_PANIC.lock().unwrap_or_else(|e| e.into_inner()).clone();
    match r {
        Err(_) => Err(format!("the decoder itself panicked: {last}")),
        Ok(Err(e)) => Err(e),
        Ok(Ok(())) if panics > 0 => Err(format!("{panics} panic(s) inside the library: {last}")),
        Ok(Ok(())) => Ok(()),
    }
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && !p
                    .file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        })
        .collect();
    v.sort();
    v
}

fn replay_dir(rel: &str, min_files: usize) {
    let _s = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    let inputs = files(&dir);
    assert!(
        inputs.len() >= min_files,
        "{} holds {} files",
        dir.display(),
        inputs.len()
    );
    let failures: Vec<String> = inputs
        .iter()
        .filter_map(|p| {
            let data =
                std::fs::read(p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
            check(&data).err().map(|e| format!("{}: {e}", p.display()))
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} input(s) failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn seed_corpus_keeps_every_invariant() {
    replay_dir("fuzz/corpus/gl_calls", 20);
}

#[test]
fn past_fuzzing_failures_stay_fixed() {
    replay_dir("fuzz/regressions/gl_calls", 1);
}

/// xorshift64*: a fixed, dependency-free generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
}

#[test]
fn random_inputs_keep_every_invariant() {
    let _s = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let secs: f64 = std::env::var("GL_LITE_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10.0);
    let seed: u64 = std::env::var("GL_LITE_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5EED_6117);
    let mut rng = Rng(seed | 1);
    let corpus = files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/gl_calls"));
    let seeds: Vec<Vec<u8>> = corpus
        .iter()
        .filter_map(|p| std::fs::read(p).ok())
        .collect();
    let start = Instant::now();
    let mut n = 0;
    while start.elapsed() < Duration::from_secs_f64(secs) && n < 20_000 {
        // Half the inputs are fresh random bytes, half are mutated seeds.
        let data: Vec<u8> = if n % 2 == 0 || seeds.is_empty() {
            let len = (rng.next() % 1500) as usize;
            (0..len).map(|_| rng.next() as u8).collect()
        } else {
            let mut d = seeds[(rng.next() as usize) % seeds.len()].clone();
            for _ in 0..1 + rng.next() % 8 {
                if d.is_empty() {
                    break;
                }
                let at = (rng.next() as usize) % d.len();
                match rng.next() % 3 {
                    0 => d[at] = rng.next() as u8,
                    1 => d.insert(at, rng.next() as u8),
                    _ => {
                        d.remove(at);
                    }
                }
            }
            d
        };
        if let Err(e) = check(&data) {
            let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz-failures");
            let _ = std::fs::create_dir_all(&dir);
            let file = dir.join(format!("seed{seed}-input{n}"));
            let _ = std::fs::write(&file, &data);
            panic!(
                "random input {n} (seed {seed}) failed: {e}\nwritten to {}",
                file.display()
            );
        }
        n += 1;
    }
    eprintln!(
        "fuzz_replay: {n} random inputs in {:.1} s, all invariants held",
        start.elapsed().as_secs_f64()
    );
    assert!(n > 0);
}
