//! Action servers (rclcpp_action's `Server`) and the goal handles their code keeps to report
//! on and finish goals.

use std::cell::RefCell;
use std::rc::{Rc, Weak};
use std::time::Duration;

use super::dds::{ServerEndpoints, feedback_qos, status_qos};
use super::protocol::{
    Endpoints, FeedbackMessage, GetResult, GetResultRequest, GetResultResponse, SendGoal,
    SendGoalRequest, SendGoalResponse,
};
use super::{ActionType, GoalStatusCode};
use crate::clock::NodeClock;
use crate::error::{Error, Result};
use crate::msg::action_msgs::{
    CancelGoal, CancelGoalRequest, CancelGoalResponse, GoalInfo, GoalStatus, GoalStatusArray,
};
use crate::msg::builtin_interfaces::Time;
use crate::msg::unique_identifier_msgs::UUID;
use crate::node::NodeContext;
use crate::publisher::Publisher;
use crate::service::{Service, ServiceResponder};

/// How long a server keeps the result of an ended goal for clients that ask for it late:
/// rcl_action's default, 15 minutes of node time.
pub const RESULT_TIMEOUT: Duration = Duration::from_secs(15 * 60);

/// What the goal callback decides about a new goal (rclcpp_action's `GoalResponse`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalResponse {
    /// Reject it: the client's goal response says so and no handle is made.
    Reject,
    /// Accept it and start executing at once: the accepted callback gets an executing goal.
    AcceptAndExecute,
    /// Accept it but let the server start it later with [`ServerGoalHandle::execute`].
    AcceptAndDefer,
}

/// What the cancel callback decides about a request to cancel a goal (rclcpp_action's
/// `CancelResponse`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CancelResponse {
    /// Keep going: the goal is not canceled.
    Reject,
    /// The goal moves to canceling; the server's code then ends it, usually with
    /// [`ServerGoalHandle::canceled`].
    Accept,
}

type GoalCallback<A> = Box<dyn FnMut(&UUID, &<A as ActionType>::Goal) -> GoalResponse>;
type CancelCallback<A> = Box<dyn FnMut(&ServerGoalHandle<A>) -> CancelResponse>;
type AcceptedCallback<A> = Box<dyn FnMut(ServerGoalHandle<A>)>;

/// One goal the server knows.
struct GoalEntry<A: ActionType> {
    info: GoalInfo,
    goal: Rc<A::Goal>,
    status: GoalStatusCode,
    /// The result, once the goal has ended.
    result: Option<A::Result>,
    /// When it ended (node time), for the result timeout.
    ended: Option<Time>,
    /// Result requests that wait for the goal to end.
    waiting: Vec<ServiceResponder<GetResult<A>>>,
}

struct ServerState<A: ActionType> {
    action: String,
    clock: Rc<NodeClock>,
    goals: RefCell<Vec<GoalEntry<A>>>,
    handle_goal: RefCell<GoalCallback<A>>,
    handle_cancel: RefCell<CancelCallback<A>>,
    handle_accepted: RefCell<AcceptedCallback<A>>,
    feedback: Publisher<FeedbackMessage<A>>,
    status: Publisher<GoalStatusArray>,
}

impl<A: ActionType> ServerState<A> {
    fn handle(self: &Rc<Self>, goal_id: UUID, goal: Rc<A::Goal>) -> ServerGoalHandle<A> {
        ServerGoalHandle {
            server: Rc::downgrade(self),
            action: self.action.clone(),
            goal_id,
            goal,
        }
    }

    /// Forgets goals whose results have been kept for [`RESULT_TIMEOUT`].
    fn expire_results(&self) {
        let now = self.clock.now();
        self.goals.borrow_mut().retain(|goal| match goal.ended {
            Some(ended) => now.since(ended) < RESULT_TIMEOUT,
            None => true,
        });
    }

    fn publish_status(&self) -> Result<()> {
        let status_list = self
            .goals
            .borrow()
            .iter()
            .map(|goal| GoalStatus {
                goal_info: goal.info,
                status: goal.status.as_i8(),
            })
            .collect();
        self.status.publish(&GoalStatusArray { status_list })
    }

    fn on_send_goal(
        self: &Rc<Self>,
        request: &SendGoalRequest<A>,
        responder: ServiceResponder<SendGoal<A>>,
    ) -> Result<()> {
        self.expire_results();
        let goal_id = request.goal_id;
        let duplicate = self
            .goals
            .borrow()
            .iter()
            .any(|goal| goal.info.goal_id == goal_id);
        let decision = if duplicate {
            GoalResponse::Reject
        } else {
            (self.handle_goal.borrow_mut())(&goal_id, &request.goal)
        };
        if decision == GoalResponse::Reject {
            return responder.send(SendGoalResponse::new(false, Time::ZERO));
        }
        let stamp = self.clock.now();
        let goal = Rc::new(request.goal.clone());
        let status = match decision {
            GoalResponse::AcceptAndExecute => GoalStatusCode::Executing,
            _ => GoalStatusCode::Accepted,
        };
        self.goals.borrow_mut().push(GoalEntry {
            info: GoalInfo { goal_id, stamp },
            goal: Rc::clone(&goal),
            status,
            result: None,
            ended: None,
            waiting: Vec::new(),
        });
        responder.send(SendGoalResponse::new(true, stamp))?;
        self.publish_status()?;
        (self.handle_accepted.borrow_mut())(self.handle(goal_id, goal));
        Ok(())
    }

    fn on_cancel(
        self: &Rc<Self>,
        request: &CancelGoalRequest,
        responder: ServiceResponder<CancelGoal>,
    ) -> Result<()> {
        let GoalInfo { goal_id, stamp } = request.goal_info;
        let everything = goal_id.is_zero() && stamp == Time::ZERO;
        let (candidates, named): (Vec<_>, Option<GoalStatusCode>) = {
            let goals = self.goals.borrow();
            let candidates = goals
                .iter()
                .filter(|goal| goal.status.is_cancelable())
                .filter(|goal| {
                    everything
                        || goal.info.goal_id == goal_id
                        || (stamp != Time::ZERO && goal.info.stamp <= stamp)
                })
                .map(|goal| (goal.info, Rc::clone(&goal.goal)))
                .collect();
            let named = goals
                .iter()
                .find(|goal| !goal_id.is_zero() && goal.info.goal_id == goal_id)
                .map(|goal| goal.status);
            (candidates, named)
        };
        let mut response = CancelGoalResponse::default();
        if candidates.is_empty() && !goal_id.is_zero() {
            response.return_code = match named {
                None => CancelGoalResponse::ERROR_UNKNOWN_GOAL_ID,
                Some(_) => CancelGoalResponse::ERROR_GOAL_TERMINATED,
            };
            return responder.send(response);
        }
        for (info, goal) in &candidates {
            let handle = self.handle(info.goal_id, Rc::clone(goal));
            if (self.handle_cancel.borrow_mut())(&handle) == CancelResponse::Accept
                && handle.transition(GoalStatusCode::Canceling, None).is_ok()
            {
                response.goals_canceling.push(*info);
            }
        }
        if !candidates.is_empty() && response.goals_canceling.is_empty() {
            response.return_code = CancelGoalResponse::ERROR_REJECTED;
        }
        if !response.goals_canceling.is_empty() {
            self.publish_status()?;
        }
        responder.send(response)
    }

    fn on_get_result(
        &self,
        request: &GetResultRequest<A>,
        responder: ServiceResponder<GetResult<A>>,
    ) -> Result<()> {
        let mut goals = self.goals.borrow_mut();
        let Some(goal) = goals
            .iter_mut()
            .find(|goal| goal.info.goal_id == request.goal_id)
        else {
            drop(goals);
            return responder.send(GetResultResponse {
                status: GoalStatus::STATUS_UNKNOWN,
                result: A::Result::default(),
            });
        };
        match &goal.result {
            Some(result) => {
                let response = GetResultResponse {
                    status: goal.status.as_i8(),
                    result: result.clone(),
                };
                drop(goals);
                responder.send(response)
            }
            None => {
                goal.waiting.push(responder);
                Ok(())
            }
        }
    }
}

/// A goal as the server's code sees it (rclcpp_action's `ServerGoalHandle`): the code keeps
/// it (cloning is cheap) and, from any later callback of the executor (a timer, a
/// subscription), publishes feedback on it and finally succeeds, aborts or cancels it.
pub struct ServerGoalHandle<A: ActionType> {
    server: Weak<ServerState<A>>,
    action: String,
    goal_id: UUID,
    goal: Rc<A::Goal>,
}

impl<A: ActionType> Clone for ServerGoalHandle<A> {
    fn clone(&self) -> Self {
        ServerGoalHandle {
            server: Weak::clone(&self.server),
            action: self.action.clone(),
            goal_id: self.goal_id,
            goal: Rc::clone(&self.goal),
        }
    }
}

impl<A: ActionType> std::fmt::Debug for ServerGoalHandle<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ServerGoalHandle")
            .field("action", &self.action)
            .field("goal_id", &self.goal_id)
            .field("status", &self.status())
            .finish_non_exhaustive()
    }
}

impl<A: ActionType> ServerGoalHandle<A> {
    /// The goal's id.
    pub fn goal_id(&self) -> UUID {
        self.goal_id
    }

    /// The goal.
    pub fn goal(&self) -> &A::Goal {
        &self.goal
    }

    /// The goal's state; [`GoalStatusCode::Unknown`] once the server is gone or has
    /// forgotten the goal.
    pub fn status(&self) -> GoalStatusCode {
        self.server
            .upgrade()
            .and_then(|server| {
                server
                    .goals
                    .borrow()
                    .iter()
                    .find(|goal| goal.info.goal_id == self.goal_id)
                    .map(|goal| goal.status)
            })
            .unwrap_or(GoalStatusCode::Unknown)
    }

    /// Whether the goal is accepted, executing or canceling (not ended).
    pub fn is_active(&self) -> bool {
        matches!(
            self.status(),
            GoalStatusCode::Accepted | GoalStatusCode::Executing | GoalStatusCode::Canceling
        )
    }

    /// Whether the goal is executing.
    pub fn is_executing(&self) -> bool {
        self.status() == GoalStatusCode::Executing
    }

    /// Whether a cancel request was accepted for the goal: the code should wind it down and
    /// call [`ServerGoalHandle::canceled`].
    pub fn is_canceling(&self) -> bool {
        self.status() == GoalStatusCode::Canceling
    }

    /// Starts executing a goal accepted with [`GoalResponse::AcceptAndDefer`].
    pub fn execute(&self) -> Result<()> {
        self.transition(GoalStatusCode::Executing, None)
    }

    /// Publishes feedback on the goal; an error once the goal has ended or the server is
    /// gone.
    pub fn publish_feedback(&self, feedback: &A::Feedback) -> Result<()> {
        let server = self.server()?;
        let status = self.status();
        if !self.is_active() {
            return Err(Error::InvalidGoalTransition {
                action: self.action.clone(),
                goal_id: self.goal_id.to_string(),
                from: status.name(),
                to: "feedback",
            });
        }
        server.feedback.publish(&FeedbackMessage {
            goal_id: self.goal_id,
            feedback: feedback.clone(),
        })
    }

    /// Ends the goal as reached (from executing or canceling) with its result.
    pub fn succeed(&self, result: A::Result) -> Result<()> {
        self.transition(GoalStatusCode::Succeeded, Some(result))
    }

    /// Ends the goal as failed (from executing or canceling) with its result.
    pub fn abort(&self, result: A::Result) -> Result<()> {
        self.transition(GoalStatusCode::Aborted, Some(result))
    }

    /// Ends a canceling goal as canceled, with its result.
    pub fn canceled(&self, result: A::Result) -> Result<()> {
        self.transition(GoalStatusCode::Canceled, Some(result))
    }

    fn server(&self) -> Result<Rc<ServerState<A>>> {
        self.server
            .upgrade()
            .ok_or_else(|| Error::ActionServerGone {
                action: self.action.clone(),
            })
    }

    /// Moves the goal to `to`; a terminal state stores `result` and answers the result
    /// requests waiting for it. Publishes the new status, except for canceling, which the
    /// cancel request's handling publishes once for all goals it cancels.
    fn transition(&self, to: GoalStatusCode, result: Option<A::Result>) -> Result<()> {
        let server = self.server()?;
        let (waiting, response) = {
            let mut goals = server.goals.borrow_mut();
            let Some(goal) = goals
                .iter_mut()
                .find(|goal| goal.info.goal_id == self.goal_id)
            else {
                return Err(Error::InvalidGoalTransition {
                    action: self.action.clone(),
                    goal_id: self.goal_id.to_string(),
                    from: GoalStatusCode::Unknown.name(),
                    to: to.name(),
                });
            };
            goal.status = goal.status.transition(to, &self.action, &self.goal_id)?;
            if to.is_terminal() {
                goal.ended = Some(server.clock.now());
                goal.result = result;
            }
            match &goal.result {
                Some(result) => {
                    let response = GetResultResponse::<A> {
                        status: to.as_i8(),
                        result: result.clone(),
                    };
                    (std::mem::take(&mut goal.waiting), Some(response))
                }
                None => (Vec::new(), None),
            }
        };
        if to != GoalStatusCode::Canceling {
            server.publish_status()?;
        }
        if let Some(response) = response {
            for responder in waiting {
                responder.send(response.clone())?;
            }
        }
        Ok(())
    }
}

/// An action server (rclcpp_action's `Server`): the goal callback accepts or rejects each
/// goal, the cancel callback each request to cancel one, and the accepted callback gets
/// the handle of every accepted goal. Serves while the handle lives.
///
/// It is made of the action's three services and two publishers, which over DDS carry
/// ROS 2's names and types: `<action>/_action/send_goal`, `cancel_goal`, `get_result`,
/// `feedback` and `status`. Results of ended goals are kept for [`RESULT_TIMEOUT`] of node
/// time (forgotten at the next goal after that).
pub struct ActionServer<A: ActionType> {
    state: Rc<ServerState<A>>,
    _services: (
        Service<SendGoal<A>>,
        Service<CancelGoal>,
        Service<GetResult<A>>,
    ),
}

impl<A: ActionType> std::fmt::Debug for ActionServer<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ActionServer")
            .field("action", &self.state.action)
            .field("type", &A::TYPE_NAME)
            .finish_non_exhaustive()
    }
}

impl<A: ActionType> ActionServer<A> {
    pub(crate) fn new(
        node: &NodeContext,
        name: &str,
        handle_goal: GoalCallback<A>,
        handle_cancel: CancelCallback<A>,
        handle_accepted: AcceptedCallback<A>,
    ) -> Result<ActionServer<A>> {
        node.core.check_running()?;
        let action = node.resolve(name)?;
        let names = Endpoints::of(&action);
        let dds = ServerEndpoints::<A>::new(&action);
        let state = Rc::new(ServerState {
            action: action.clone(),
            clock: Rc::clone(&node.clock),
            goals: RefCell::new(Vec::new()),
            handle_goal: RefCell::new(handle_goal),
            handle_cancel: RefCell::new(handle_cancel),
            handle_accepted: RefCell::new(handle_accepted),
            feedback: Publisher::with_port(node, &names.feedback, feedback_qos(), dds.feedback())?,
            status: Publisher::with_port(node, &names.status, status_qos(), dds.status())?,
        });
        let weak = Rc::downgrade(&state);
        let send_goal = Service::with_port(
            node,
            &names.send_goal,
            Box::new(move |request, responder| match weak.upgrade() {
                Some(state) => state.on_send_goal(request, responder),
                None => Ok(()),
            }),
            dds.send_goal(),
        )?;
        let weak = Rc::downgrade(&state);
        let cancel = Service::with_port(
            node,
            &names.cancel_goal,
            Box::new(move |request, responder| match weak.upgrade() {
                Some(state) => state.on_cancel(request, responder),
                None => Ok(()),
            }),
            dds.cancel_goal(),
        )?;
        let weak = Rc::downgrade(&state);
        let get_result = Service::with_port(
            node,
            &names.get_result,
            Box::new(move |request, responder| match weak.upgrade() {
                Some(state) => state.on_get_result(request, responder),
                None => Ok(()),
            }),
            dds.get_result(),
        )?;
        Ok(ActionServer {
            state,
            _services: (send_goal, cancel, get_result),
        })
    }

    /// The fully qualified action name.
    pub fn action_name(&self) -> &str {
        &self.state.action
    }

    /// The handles of the goals that have not ended, in the order they were accepted.
    pub fn active_goals(&self) -> Vec<ServerGoalHandle<A>> {
        let goals = self.state.goals.borrow();
        goals
            .iter()
            .filter(|goal| !goal.status.is_terminal())
            .map(|goal| self.state.handle(goal.info.goal_id, Rc::clone(&goal.goal)))
            .collect()
    }
}
