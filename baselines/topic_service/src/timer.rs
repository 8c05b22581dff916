//! Timers on node time (simulated by default).

use std::cell::{Cell, RefCell};
use std::rc::{Rc, Weak};
use std::time::Duration;

use crate::clock::NodeClock;
use crate::error::{Error, Result};
use crate::executor::{Core, Entity, Readiness};
use crate::msg::builtin_interfaces::duration_nanos;
use crate::node::NodeContext;

struct TimerEntity {
    id: u64,
    clock: Rc<NodeClock>,
    period: i64,
    next_due: Cell<i64>,
    canceled: Cell<bool>,
    callback: RefCell<Box<dyn FnMut()>>,
}

impl Entity for TimerEntity {
    fn fetch(&self, _core: &Core) -> Result<()> {
        Ok(())
    }

    fn readiness(&self) -> Option<Readiness> {
        let due = self.next_due.get();
        (!self.canceled.get() && self.clock.now().as_nanos() >= due)
            .then_some(Readiness::Timer(due, self.id))
    }

    fn execute(&self, _core: &Core) -> Result<()> {
        let now = self.clock.now().as_nanos();
        let due = self.next_due.get();
        let missed = (now - due) / self.period;
        self.next_due.set(due + self.period * (missed + 1));
        (self.callback.borrow_mut())();
        Ok(())
    }
}

/// A periodic timer; its callback runs in the executor while the handle lives.
pub struct Timer {
    entity: Rc<TimerEntity>,
}

impl std::fmt::Debug for Timer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Timer")
            .field("period", &self.period())
            .field("canceled", &self.is_canceled())
            .finish()
    }
}

impl Timer {
    pub(crate) fn new(
        node: &NodeContext,
        period: Duration,
        callback: Box<dyn FnMut()>,
    ) -> Result<Timer> {
        node.core.check_running()?;
        if period.is_zero() {
            return Err(Error::InvalidArgument {
                what: "a timer period must be positive".into(),
            });
        }
        let period = duration_nanos(period);
        let entity = Rc::new(TimerEntity {
            id: node.core.next_id(),
            clock: Rc::clone(&node.clock),
            period,
            next_due: Cell::new(node.clock.now().as_nanos() + period),
            canceled: Cell::new(false),
            callback: RefCell::new(callback),
        });
        let weak: Weak<dyn Entity> = Rc::downgrade(&(entity.clone() as Rc<dyn Entity>));
        node.core.register(weak);
        Ok(Timer { entity })
    }

    /// The timer's period.
    pub fn period(&self) -> Duration {
        Duration::from_nanos(self.entity.period.unsigned_abs())
    }

    /// Stops the timer until [`Timer::reset`].
    pub fn cancel(&self) {
        self.entity.canceled.set(true);
    }

    /// Whether the timer is canceled.
    pub fn is_canceled(&self) -> bool {
        self.entity.canceled.get()
    }

    /// Restarts the timer: the next call is one period from now.
    pub fn reset(&self) {
        let entity = &self.entity;
        entity.canceled.set(false);
        entity
            .next_due
            .set(entity.clock.now().as_nanos() + entity.period);
    }

    /// Node time left until the next call (zero if it is due).
    pub fn time_until_trigger(&self) -> Duration {
        let left = self.entity.next_due.get() - self.entity.clock.now().as_nanos();
        Duration::from_nanos(u64::try_from(left).unwrap_or(0))
    }
}
