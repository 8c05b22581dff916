//! Action clients (rclcpp_action's `Client`) and the goal handles they return.

use std::cell::{Cell, RefCell};
use std::collections::BTreeMap;
use std::rc::{Rc, Weak};
use std::time::{Duration, Instant};

use super::dds::{ClientEndpoints, feedback_qos, status_qos};
use super::protocol::{
    Endpoints, FeedbackMessage, GetResult, GetResultRequest, GetResultResponse, SendGoal,
    SendGoalRequest, SendGoalResponse,
};
use super::{ActionType, GoalStatusCode};
use crate::client::{Client, ResponseFuture, Slot};
use crate::dds as transport;
use crate::error::{Error, Result};
use crate::executor::{Core, Entity, Readiness};
use crate::msg::action_msgs::GoalStatusArray;
use crate::msg::action_msgs::{CancelGoal, CancelGoalRequest, CancelGoalResponse, GoalInfo};
use crate::msg::builtin_interfaces::Time;
use crate::msg::unique_identifier_msgs::UUID;
use crate::node::NodeContext;
use crate::subscription::Subscription;

/// How often, at most, a DDS action client asks discovery whether its server is still
/// there while goals are pending.
const SERVER_CHECK_INTERVAL: Duration = Duration::from_millis(50);

/// The final outcome of a goal (rclcpp_action's `WrappedResult`).
#[derive(Debug, Clone)]
pub struct WrappedResult<A: ActionType> {
    /// The goal's id.
    pub goal_id: UUID,
    /// How it ended: succeeded, canceled or aborted ([`GoalStatusCode::Unknown`] if the
    /// server did not know the goal).
    pub code: GoalStatusCode,
    /// The result the server sent.
    pub result: A::Result,
}

/// What a goal's result future holds: the result, or why there is none
/// ([`Error::ActionServerGone`] if the server disappeared before the goal ended).
pub type GoalResult<A> = Result<WrappedResult<A>>;

/// Where the goal response lands.
type GoalSlot<A> = Weak<Slot<Result<ClientGoalHandle<A>>>>;
type GoalResponseCallback<A> = Box<dyn FnOnce(&Result<ClientGoalHandle<A>>)>;
type FeedbackCallback<A> = Box<dyn FnMut(&ClientGoalHandle<A>, &<A as ActionType>::Feedback)>;
type ResultCallback<A> = Box<dyn FnOnce(&GoalResult<A>)>;

/// The callbacks of one goal (rclcpp_action's `SendGoalOptions`); all optional, all run in
/// the executor.
pub struct SendGoalOptions<A: ActionType> {
    goal_response: Option<GoalResponseCallback<A>>,
    feedback: Option<FeedbackCallback<A>>,
    result: Option<ResultCallback<A>>,
}

impl<A: ActionType> Default for SendGoalOptions<A> {
    fn default() -> Self {
        SendGoalOptions {
            goal_response: None,
            feedback: None,
            result: None,
        }
    }
}

impl<A: ActionType> std::fmt::Debug for SendGoalOptions<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SendGoalOptions")
            .field("goal_response", &self.goal_response.is_some())
            .field("feedback", &self.feedback.is_some())
            .field("result", &self.result.is_some())
            .finish()
    }
}

impl<A: ActionType> SendGoalOptions<A> {
    /// No callbacks.
    pub fn new() -> SendGoalOptions<A> {
        SendGoalOptions::default()
    }

    /// Runs when the server accepts the goal (with its handle) or rejects it (with
    /// [`Error::GoalRejected`]), or when the server is gone first.
    pub fn goal_response(
        mut self,
        callback: impl FnOnce(&Result<ClientGoalHandle<A>>) + 'static,
    ) -> SendGoalOptions<A> {
        self.goal_response = Some(Box::new(callback));
        self
    }

    /// Runs with every feedback the server publishes on the goal, in order.
    pub fn feedback(
        mut self,
        callback: impl FnMut(&ClientGoalHandle<A>, &A::Feedback) + 'static,
    ) -> SendGoalOptions<A> {
        self.feedback = Some(Box::new(callback));
        self
    }

    /// Runs once with the goal's outcome.
    pub fn result(mut self, callback: impl FnOnce(&GoalResult<A>) + 'static) -> SendGoalOptions<A> {
        self.result = Some(Box::new(callback));
        self
    }
}

/// The client's record of one goal it sent.
struct GoalRecord<A: ActionType> {
    action: String,
    goal_id: UUID,
    stamp: Cell<Time>,
    status: Cell<GoalStatusCode>,
    /// Whether the server was available when the goal was sent (only then does its
    /// disappearance fail the goal; otherwise the goal waits for one, as in rclcpp).
    sent_to_server: bool,
    goal_response: RefCell<Option<GoalResponseCallback<A>>>,
    goal_slot: RefCell<Option<GoalSlot<A>>>,
    feedback: RefCell<Option<FeedbackCallback<A>>>,
    result_callback: RefCell<Option<ResultCallback<A>>>,
    result: RefCell<Option<GoalResult<A>>>,
    result_slots: RefCell<Vec<Weak<Slot<GoalResult<A>>>>>,
}

impl<A: ActionType> GoalRecord<A> {
    fn handle(self: &Rc<Self>) -> ClientGoalHandle<A> {
        ClientGoalHandle {
            record: Rc::clone(self),
        }
    }

    /// Delivers the goal response (once).
    fn answer(self: &Rc<Self>, response: Result<ClientGoalHandle<A>>) {
        let callback = self.goal_response.borrow_mut().take();
        if let Some(callback) = callback {
            callback(&response);
        }
        let slot = self.goal_slot.borrow_mut().take();
        if let Some(slot) = slot.and_then(|slot| slot.upgrade()) {
            *slot.borrow_mut() = Some(response);
        }
    }

    /// Delivers the outcome (once): the result callback, then every result future.
    fn finish(&self, outcome: GoalResult<A>) {
        if self.result.borrow().is_some() {
            return;
        }
        if let Ok(wrapped) = &outcome {
            self.status.set(wrapped.code);
        }
        *self.result.borrow_mut() = Some(outcome.clone());
        let callback = self.result_callback.borrow_mut().take();
        if let Some(callback) = callback {
            callback(&outcome);
        }
        for slot in self.result_slots.borrow_mut().drain(..) {
            if let Some(slot) = slot.upgrade() {
                *slot.borrow_mut() = Some(outcome.clone());
            }
        }
    }
}

/// A goal as the client sees it (rclcpp_action's `ClientGoalHandle`); cloning is cheap.
pub struct ClientGoalHandle<A: ActionType> {
    record: Rc<GoalRecord<A>>,
}

impl<A: ActionType> Clone for ClientGoalHandle<A> {
    fn clone(&self) -> Self {
        ClientGoalHandle {
            record: Rc::clone(&self.record),
        }
    }
}

impl<A: ActionType> std::fmt::Debug for ClientGoalHandle<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClientGoalHandle")
            .field("action", &self.record.action)
            .field("goal_id", &self.record.goal_id)
            .field("status", &self.status())
            .finish_non_exhaustive()
    }
}

impl<A: ActionType> ClientGoalHandle<A> {
    /// The goal's id.
    pub fn goal_id(&self) -> UUID {
        self.record.goal_id
    }

    /// When the server accepted the goal (its node time).
    pub fn stamp(&self) -> Time {
        self.record.stamp.get()
    }

    /// The goal's latest known state (from the status topic and the result).
    pub fn status(&self) -> GoalStatusCode {
        self.record.status.get()
    }

    /// The goal's outcome, once it has arrived.
    pub fn result(&self) -> Option<GoalResult<A>> {
        self.record.result.borrow().clone()
    }
}

struct ClientState<A: ActionType> {
    action: String,
    node: NodeContext,
    /// The goals sent and not yet ended, by id.
    goals: Rc<RefCell<BTreeMap<UUID, Rc<GoalRecord<A>>>>>,
    id_prefix: [u8; 12],
    send_goal: Client<SendGoal<A>>,
    cancel: Client<CancelGoal>,
    get_result: Client<GetResult<A>>,
    feedback: Subscription<FeedbackMessage<A>>,
    status: Subscription<GoalStatusArray>,
    /// When the server's presence was last checked (over DDS).
    last_check: Cell<Option<Instant>>,
    /// The sequence number under which the loss of the server was noticed.
    lost: Cell<Option<u64>>,
    this: Weak<ClientState<A>>,
}

impl<A: ActionType> ClientState<A> {
    fn server_is_ready(&self) -> bool {
        self.send_goal.service_is_ready()
            && self.cancel.service_is_ready()
            && self.get_result.service_is_ready()
            && self.feedback.publisher_count() > 0
            && self.status.publisher_count() > 0
    }

    fn on_goal_response(&self, record: &Rc<GoalRecord<A>>, response: &SendGoalResponse<A>) {
        if !response.accepted {
            self.goals.borrow_mut().remove(&record.goal_id);
            record.answer(Err(Error::GoalRejected {
                action: self.action.clone(),
                goal_id: record.goal_id.to_string(),
            }));
            return;
        }
        record.stamp.set(response.stamp);
        if record.status.get() == GoalStatusCode::Unknown {
            record.status.set(GoalStatusCode::Accepted);
        }
        record.answer(Ok(record.handle()));
        let this = self.this.clone();
        let waiting = Rc::clone(record);
        let sent = self.get_result.async_send_request_with_callback(
            &GetResultRequest::new(record.goal_id),
            move |response: &GetResultResponse<A>| {
                if let Some(state) = this.upgrade() {
                    state.goals.borrow_mut().remove(&waiting.goal_id);
                }
                waiting.finish(Ok(WrappedResult {
                    goal_id: waiting.goal_id,
                    code: GoalStatusCode::from_i8(response.status),
                    result: response.result.clone(),
                }));
            },
        );
        if let Err(error) = sent {
            self.goals.borrow_mut().remove(&record.goal_id);
            record.finish(Err(error));
        }
    }

    /// Fails every pending goal that was sent to the server which is now gone.
    fn fail_pending(&self) {
        let pending: Vec<_> = {
            let mut goals = self.goals.borrow_mut();
            let lost: Vec<UUID> = goals
                .values()
                .filter(|record| record.sent_to_server)
                .map(|record| record.goal_id)
                .collect();
            lost.iter().filter_map(|id| goals.remove(id)).collect()
        };
        let gone = || Error::ActionServerGone {
            action: self.action.clone(),
        };
        for record in pending {
            record.answer(Err(gone()));
            record.finish(Err(gone()));
        }
    }

    fn request_cancel(&self, goal_info: GoalInfo) -> Result<ResponseFuture<CancelGoalResponse>> {
        self.cancel
            .async_send_request(&CancelGoalRequest { goal_info })
    }
}

/// Notices an action client's server going away, as an entity of the executor.
struct ServerWatch<A: ActionType> {
    state: Weak<ClientState<A>>,
}

impl<A: ActionType> Entity for ServerWatch<A> {
    fn fetch(&self, core: &Core) -> Result<()> {
        let Some(state) = self.state.upgrade() else {
            return Ok(());
        };
        let watched = state
            .goals
            .borrow()
            .values()
            .any(|record| record.sent_to_server);
        if !watched || state.lost.get().is_some() {
            return Ok(());
        }
        if state.node.dds.is_some() {
            let due = state
                .last_check
                .get()
                .is_none_or(|checked| checked.elapsed() >= SERVER_CHECK_INTERVAL);
            if !due {
                return Ok(());
            }
            state.last_check.set(Some(Instant::now()));
        }
        if !state.server_is_ready() {
            state.lost.set(Some(core.next_seq()));
        }
        Ok(())
    }

    fn readiness(&self) -> Option<Readiness> {
        let state = self.state.upgrade()?;
        state.lost.get().map(Readiness::Message)
    }

    fn execute(&self, _core: &Core) -> Result<()> {
        if let Some(state) = self.state.upgrade() {
            state.lost.set(None);
            state.fail_pending();
        }
        Ok(())
    }
}

/// An action client (rclcpp_action's `Client`): sends goals with their callbacks, cancels
/// them, and reports their status, feedback and results. Over DDS it uses ROS 2's names
/// and types (see [`ActionServer`](super::ActionServer)).
///
/// If the server disappears while a goal sent to it is pending, the goal fails with
/// [`Error::ActionServerGone`] (its goal response, if still awaited, and its result).
pub struct ActionClient<A: ActionType> {
    state: Rc<ClientState<A>>,
    _watch: Rc<ServerWatch<A>>,
}

impl<A: ActionType> std::fmt::Debug for ActionClient<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ActionClient")
            .field("action", &self.state.action)
            .field("type", &A::TYPE_NAME)
            .finish_non_exhaustive()
    }
}

impl<A: ActionType> ActionClient<A> {
    pub(crate) fn new(node: &NodeContext, name: &str) -> Result<ActionClient<A>> {
        node.core.check_running()?;
        let action = node.resolve(name)?;
        let names = Endpoints::of(&action);
        let dds = ClientEndpoints::<A>::new(&action);
        let goals: Rc<RefCell<BTreeMap<UUID, Rc<GoalRecord<A>>>>> = Rc::default();
        let feedback_goals = Rc::clone(&goals);
        let feedback = Subscription::with_port(
            node,
            &names.feedback,
            feedback_qos(),
            Box::new(move |message: &FeedbackMessage<A>| {
                let record = feedback_goals.borrow().get(&message.goal_id).cloned();
                if let Some(record) = record {
                    let callback = record.feedback.borrow_mut().take();
                    if let Some(mut callback) = callback {
                        callback(&record.handle(), &message.feedback);
                        *record.feedback.borrow_mut() = Some(callback);
                    }
                }
            }),
            dds.feedback(),
        )?;
        let status_goals = Rc::clone(&goals);
        let status = Subscription::with_port(
            node,
            &names.status,
            status_qos(),
            Box::new(move |message: &GoalStatusArray| {
                let goals = status_goals.borrow();
                for status in &message.status_list {
                    if let Some(record) = goals.get(&status.goal_info.goal_id) {
                        record.status.set(GoalStatusCode::from_i8(status.status));
                    }
                }
            }),
            dds.status(),
        )?;
        let id_prefix = match &node.dds {
            Some(dds_node) => dds_node.guid_prefix(),
            None => {
                let mut prefix = [0; 12];
                prefix[0] = 1;
                prefix
            }
        };
        let send_goal = Client::with_port(node, &names.send_goal, dds.send_goal())?;
        let cancel = Client::with_port(node, &names.cancel_goal, dds.cancel_goal())?;
        let get_result = Client::with_port(node, &names.get_result, dds.get_result())?;
        let state = Rc::new_cyclic(|this| ClientState {
            action,
            node: node.clone(),
            goals,
            id_prefix,
            send_goal,
            cancel,
            get_result,
            feedback,
            status,
            last_check: Cell::new(None),
            lost: Cell::new(None),
            this: this.clone(),
        });
        let watch = Rc::new(ServerWatch {
            state: Rc::downgrade(&state),
        });
        let weak: Weak<dyn Entity> = Rc::downgrade(&(watch.clone() as Rc<dyn Entity>));
        node.core.register(weak);
        Ok(ActionClient {
            state,
            _watch: watch,
        })
    }

    /// The fully qualified action name.
    pub fn action_name(&self) -> &str {
        &self.state.action
    }

    /// Whether a server of the action is available: its three services and two topics are
    /// there (over DDS: discovered).
    pub fn action_server_is_ready(&self) -> bool {
        self.state.server_is_ready()
    }

    /// Waits until a server is available; [`Error::Timeout`] if none appears within
    /// `timeout` (in-process: if there is none now).
    pub fn wait_for_action_server(&self, timeout: Duration) -> Result<()> {
        let what = || format!("the action server {}", self.state.action);
        if self.state.node.dds.is_none() {
            return if self.action_server_is_ready() {
                Ok(())
            } else {
                Err(Error::Timeout {
                    what: what(),
                    waited: Duration::ZERO,
                })
            };
        }
        transport::wait_until(what, timeout, || self.action_server_is_ready())?;
        transport::settle_match();
        Ok(())
    }

    /// Sends a goal. The returned future (and the goal response callback) gets the goal's
    /// handle once the server accepts it, or [`Error::GoalRejected`]; the client then asks
    /// for the result at once, which arrives in the result callback and in
    /// [`ActionClient::async_get_result`]'s futures.
    pub fn async_send_goal(
        &self,
        goal: &A::Goal,
        options: SendGoalOptions<A>,
    ) -> Result<ResponseFuture<Result<ClientGoalHandle<A>>>> {
        let state = &self.state;
        state.node.core.check_running()?;
        let mut uuid = [0; 16];
        uuid[..12].copy_from_slice(&state.id_prefix);
        // Unique within the executor; the prefix makes it unique on the domain.
        let counter = state.node.core.next_id().to_be_bytes();
        uuid[12..].copy_from_slice(&counter[4..]);
        let goal_id = UUID { uuid };
        let (future, slot) = ResponseFuture::pending(&state.action);
        let record = Rc::new(GoalRecord {
            action: state.action.clone(),
            goal_id,
            stamp: Cell::new(Time::ZERO),
            status: Cell::new(GoalStatusCode::Unknown),
            sent_to_server: state.server_is_ready(),
            goal_response: RefCell::new(options.goal_response),
            goal_slot: RefCell::new(Some(Rc::downgrade(&slot))),
            feedback: RefCell::new(options.feedback),
            result_callback: RefCell::new(options.result),
            result: RefCell::new(None),
            result_slots: RefCell::new(Vec::new()),
        });
        state.goals.borrow_mut().insert(goal_id, Rc::clone(&record));
        let this = Rc::downgrade(state);
        let answered = Rc::clone(&record);
        let sent = state.send_goal.async_send_request_with_callback(
            &SendGoalRequest {
                goal_id,
                goal: goal.clone(),
            },
            move |response: &SendGoalResponse<A>| {
                if let Some(state) = this.upgrade() {
                    state.on_goal_response(&answered, response);
                }
            },
        );
        if let Err(error) = sent {
            state.goals.borrow_mut().remove(&goal_id);
            return Err(error);
        }
        Ok(future)
    }

    /// A future of the goal's outcome (ready at once if it has arrived).
    pub fn async_get_result(&self, handle: &ClientGoalHandle<A>) -> ResponseFuture<GoalResult<A>> {
        let (future, slot) = ResponseFuture::pending(&self.state.action);
        let record = &handle.record;
        match &*record.result.borrow() {
            Some(outcome) => *slot.borrow_mut() = Some(outcome.clone()),
            None => record.result_slots.borrow_mut().push(Rc::downgrade(&slot)),
        }
        future
    }

    /// Asks the server to cancel a goal; the future gets the server's answer.
    pub fn async_cancel_goal(
        &self,
        handle: &ClientGoalHandle<A>,
    ) -> Result<ResponseFuture<CancelGoalResponse>> {
        self.state.request_cancel(GoalInfo {
            goal_id: handle.goal_id(),
            stamp: Time::ZERO,
        })
    }

    /// Asks the server to cancel all its goals, this client's and others'.
    pub fn async_cancel_all_goals(&self) -> Result<ResponseFuture<CancelGoalResponse>> {
        self.state.request_cancel(GoalInfo::default())
    }

    /// Asks the server to cancel all goals it accepted at or before `stamp`.
    pub fn async_cancel_goals_before(
        &self,
        stamp: Time,
    ) -> Result<ResponseFuture<CancelGoalResponse>> {
        self.state.request_cancel(GoalInfo {
            goal_id: UUID::ZERO,
            stamp,
        })
    }
}
