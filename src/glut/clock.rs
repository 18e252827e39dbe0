//! The deterministic clock and timer queue of a headless GLUT run.
//!
//! Time starts at 0 when the program starts and only moves between frames: each frame
//! advances it by [`FRAME_MS`] (1000/60 ms, a 60 Hz display), and `glutGet(GLUT_ELAPSED_TIME)`
//! reports it rounded down to whole milliseconds. Timers registered with `glutTimerFunc`
//! fire, in order of due time (then registration order), once the clock reaches their due
//! time. When nothing requested a redisplay after a frame's idle call, the clock jumps to the
//! next timer's due time so that timer-driven animations produce a new frame per frame.

/// Milliseconds per frame.
pub const FRAME_MS: f64 = 1000.0 / 60.0;

/// A pending `glutTimerFunc` callback.
#[derive(Clone, Copy, Debug)]
pub struct Timer<F: Copy> {
    pub due: f64,
    pub seq: u64,
    pub func: F,
    pub value: i32,
}

/// Clock plus pending timers.
#[derive(Debug)]
pub struct Clock<F: Copy> {
    pub now: f64,
    timers: Vec<Timer<F>>,
    seq: u64,
}

impl<F: Copy> Default for Clock<F> {
    fn default() -> Self {
        Clock {
            now: 0.0,
            timers: Vec::new(),
            seq: 0,
        }
    }
}

impl<F: Copy> Clock<F> {
    /// `glutGet(GLUT_ELAPSED_TIME)`.
    pub fn elapsed_ms(&self) -> i32 {
        // The epsilon absorbs the rounding of repeated 1000/60 steps (60 frames = 1000 ms).
        (self.now + 1e-6).floor() as i32
    }

    /// Registers a timer `msecs` from now.
    pub fn add(&mut self, msecs: u32, func: F, value: i32) {
        self.seq += 1;
        self.timers.push(Timer {
            due: self.now + msecs as f64,
            seq: self.seq,
            func,
            value,
        });
    }

    /// Removes and returns the timers due now, earliest first. Timers that their callbacks
    /// register while these run wait for the next call.
    pub fn take_due(&mut self) -> Vec<Timer<F>> {
        let now = self.now;
        let mut due: Vec<Timer<F>> = self
            .timers
            .iter()
            .filter(|t| t.due <= now)
            .copied()
            .collect();
        self.timers.retain(|t| t.due > now);
        due.sort_by(|a, b| a.due.total_cmp(&b.due).then(a.seq.cmp(&b.seq)));
        due
    }

    /// The due time of the earliest pending timer.
    pub fn next_due(&self) -> Option<f64> {
        self.timers
            .iter()
            .map(|t| t.due)
            .min_by(|a, b| a.total_cmp(b))
    }

    pub fn advance_frame(&mut self) {
        self.now += FRAME_MS;
    }

    /// Moves the clock forward to `t` (never backwards).
    pub fn jump_to(&mut self, t: f64) {
        if t > self.now {
            self.now = t;
        }
    }

    pub fn pending(&self) -> usize {
        self.timers.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_advance_sixty_hertz() {
        let mut c: Clock<u8> = Clock::default();
        assert_eq!(c.elapsed_ms(), 0);
        for _ in 0..60 {
            c.advance_frame();
        }
        assert_eq!(c.elapsed_ms(), 1000);
        c.advance_frame();
        assert_eq!(c.elapsed_ms(), 1016);
    }

    #[test]
    fn timers_fire_in_order() {
        let mut c: Clock<u8> = Clock::default();
        c.add(30, 1, 10);
        c.add(10, 2, 20);
        c.add(10, 3, 30);
        c.advance_frame(); // 16.7 ms
        let d = c.take_due();
        assert_eq!(d.iter().map(|t| t.func).collect::<Vec<_>>(), vec![2, 3]);
        assert_eq!(c.pending(), 1);
        assert_eq!(c.next_due(), Some(30.0));
        c.jump_to(c.next_due().unwrap());
        let d = c.take_due();
        assert_eq!((d[0].func, d[0].value), (1, 10));
        assert!(c.take_due().is_empty());
        c.jump_to(5.0);
        assert_eq!(c.now, 30.0);
    }
}
