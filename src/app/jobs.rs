//! Work kept off the frame: the heatmaps at a new window, the refined preview, the analyses and
//! file loads. On the desktop each job gets a worker thread. The browser's plain WebAssembly
//! has no threads, so there a job waits in a queue that [`run_queued`] works through after the
//! frame is drawn, a few milliseconds at a time: the window stays responsive and what the
//! quick first pass showed is refined over the next frames.

/// Runs `job` off the frame: on a worker thread (desktop) or after this frame (browser).
pub fn spawn(job: impl FnOnce() + Send + 'static) {
    #[cfg(not(target_arch = "wasm32"))]
    std::thread::spawn(job);
    #[cfg(target_arch = "wasm32")]
    queue::push(Box::new(job));
}

/// Runs queued jobs, oldest first, until they have run for `budget` or none is left (a job is
/// never cut short); returns whether any are still waiting. While `held` (a drag under way)
/// none runs, so that a slider or a pan follows the pointer at the frame rate and the work
/// lands when the pointer lets go. On the desktop the queue is always empty: jobs are threads.
pub fn run_queued(budget: web_time::Duration, held: bool) -> bool {
    #[cfg(target_arch = "wasm32")]
    {
        if held {
            // No frame is asked for: letting go of the pointer brings one.
            return false;
        }
        queue::run(budget)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = (budget, held);
        false
    }
}

#[cfg(target_arch = "wasm32")]
mod queue {
    use std::cell::RefCell;
    use std::collections::VecDeque;
    use web_time::{Duration, Instant};

    type Job = Box<dyn FnOnce()>;

    thread_local! {
        static QUEUE: RefCell<VecDeque<Job>> = const { RefCell::new(VecDeque::new()) };
    }

    pub fn push(job: Job) {
        QUEUE.with(|q| q.borrow_mut().push_back(job));
    }

    fn waiting() -> bool {
        QUEUE.with(|q| !q.borrow().is_empty())
    }

    pub fn run(budget: Duration) -> bool {
        let t0 = Instant::now();
        loop {
            // The job runs with the queue released, so that it may queue more.
            let Some(job) = QUEUE.with(|q| q.borrow_mut().pop_front()) else {
                return false;
            };
            job();
            if t0.elapsed() >= budget {
                return waiting();
            }
        }
    }
}
