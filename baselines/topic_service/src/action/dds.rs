//! The DDS endpoints of actions. Only ros2-client's action server and client create
//! services and topics with ROS 2's action type names
//! (`<package>::action::dds_::<Name>_SendGoal_Request_`, `..._FeedbackMessage_`), so an
//! action's services, publishers and subscriptions take their DDS ports from those; the
//! messages cross between ros2-client's action types and this crate's by transcoding, the
//! two having the same CDR layout.

use std::cell::RefCell;
use std::rc::Rc;

use ros2_client::action::{ActionClientQosPolicies, ActionServerQosPolicies};
use ros2_client::{ActionTypeName, RmwRequestId, ServiceMapping};
use serde::Serialize;
use serde::de::DeserializeOwned;

use super::ActionType;
use super::protocol::{FeedbackMessage, GetResult, SendGoal};
use crate::cdr::transcode;
use crate::client::MakeClientPort;
use crate::dds::{self, ClientPort, DdsNode, ServerPort, Wire};
use crate::error::{Error, Result};
use crate::msg::action_msgs::{CancelGoal, GoalStatusArray};
use crate::msg::{ServiceType, split_type_name};
use crate::publisher::MakeWriterPort;
use crate::qos::Qos;
use crate::service::MakeServerPort;
use crate::subscription::MakeReaderPort;

type RosServer<A> = ros2_client::action::ActionServer<
    Wire<<A as ActionType>::Goal>,
    Wire<<A as ActionType>::Result>,
    Wire<<A as ActionType>::Feedback>,
>;
type RosClient<A> = ros2_client::action::ActionClient<
    Wire<<A as ActionType>::Goal>,
    Wire<<A as ActionType>::Result>,
    Wire<<A as ActionType>::Feedback>,
>;

/// A ros2-client action server's method that takes the next request of one service.
type ServerRead<A, Req, E> =
    fn(&RosServer<A>) -> std::result::Result<Option<(RmwRequestId, Req)>, E>;

/// The feedback QoS of ROS 2 actions: reliable, volatile, keep last 10.
pub(crate) fn feedback_qos() -> Qos {
    Qos::keep_last(10)
}

/// The status QoS of ROS 2 actions: reliable, transient local, keep last 1.
pub(crate) fn status_qos() -> Qos {
    Qos::latched()
}

fn type_name<A: ActionType>() -> ActionTypeName {
    let (package, name) = split_type_name(A::TYPE_NAME);
    ActionTypeName::new(package, name)
}

fn dds_error(action: &str, what: &str, error: impl std::fmt::Debug) -> Error {
    Error::dds(format!("{what} of the action {action}"), error)
}

/// A ros2-client action endpoint, made when the first port needs it.
struct Made<T> {
    action: String,
    endpoint: RefCell<Option<Rc<T>>>,
}

impl<T> Made<T> {
    fn new(action: &str) -> Made<T> {
        Made {
            action: action.to_owned(),
            endpoint: RefCell::new(None),
        }
    }

    /// The endpoint, made by `make` from the action's DDS name the first time.
    fn get(
        &self,
        make: impl FnOnce(&ros2_client::Name) -> std::result::Result<T, ros2_client::CreateError>,
    ) -> Result<Rc<T>> {
        if let Some(endpoint) = &*self.endpoint.borrow() {
            return Ok(Rc::clone(endpoint));
        }
        let endpoint = make(&dds::ros_name(&self.action)?)
            .map_err(|e| dds_error(&self.action, "create the endpoints", e))?;
        let endpoint = Rc::new(endpoint);
        *self.endpoint.borrow_mut() = Some(Rc::clone(&endpoint));
        Ok(endpoint)
    }
}

/// The ros2-client action server behind one action server, made with its first endpoint.
pub(crate) struct ServerEndpoints<A: ActionType> {
    action: String,
    server: Made<RosServer<A>>,
}

impl<A: ActionType> ServerEndpoints<A> {
    /// The endpoints of the action `action` (fully qualified), not made yet.
    pub(crate) fn new(action: &str) -> Rc<ServerEndpoints<A>> {
        Rc::new(ServerEndpoints {
            action: action.to_owned(),
            server: Made::new(action),
        })
    }

    fn server(&self, dds_node: &DdsNode) -> Result<Rc<RosServer<A>>> {
        self.server.get(|name| {
            let services = Qos::services().to_ros2();
            dds_node.node.borrow_mut().create_action_server(
                ServiceMapping::Enhanced,
                name,
                &type_name::<A>(),
                ActionServerQosPolicies {
                    goal_service: services.clone(),
                    result_service: services.clone(),
                    cancel_service: services,
                    feedback_publisher: feedback_qos().to_ros2(),
                    status_publisher: status_qos().to_ros2(),
                },
            )
        })
    }

    /// A service port on the server's `receive` and `respond` methods, its messages
    /// transcoded; `what` names the two operations in errors.
    fn serve<S, Req, Resp, ReadError, WriteError>(
        self: &Rc<Self>,
        receive: ServerRead<A, Req, ReadError>,
        respond: fn(&RosServer<A>, RmwRequestId, Resp) -> std::result::Result<(), WriteError>,
        what: [&'static str; 2],
    ) -> MakeServerPort<S>
    where
        S: ServiceType,
        Req: Serialize + 'static,
        Resp: DeserializeOwned + 'static,
        ReadError: std::fmt::Debug + 'static,
        WriteError: std::fmt::Debug + 'static,
    {
        let endpoints = Rc::clone(self);
        Box::new(move |dds_node, _| {
            let server = endpoints.server(dds_node)?;
            let reader = Rc::clone(&server);
            let action = endpoints.action.clone();
            let action_too = action.clone();
            Ok(ServerPort {
                receive: Box::new(move || {
                    receive(&reader)
                        .map_err(|e| dds_error(&action, what[0], e))?
                        .map(|(id, request)| Ok((id, transcode(&request)?)))
                        .transpose()
                }),
                respond: Box::new(move |id, response| {
                    respond(&server, id, transcode(&response)?)
                        .map_err(|e| dds_error(&action_too, what[1], e))
                }),
            })
        })
    }

    /// The port of the send_goal service.
    pub(crate) fn send_goal(self: &Rc<Self>) -> MakeServerPort<SendGoal<A>> {
        self.serve::<SendGoal<A>, _, _, _, _>(
            |server| server.receive_goal(),
            |server, id, response| server.send_goal_response(id, response),
            ["read a goal", "answer a goal"],
        )
    }

    /// The port of the cancel_goal service.
    pub(crate) fn cancel_goal(self: &Rc<Self>) -> MakeServerPort<CancelGoal> {
        self.serve::<CancelGoal, _, _, _, _>(
            |server| server.receive_cancel_request(),
            |server, id, response| server.send_cancel_response(id, response),
            ["read a cancel request", "answer a cancel request"],
        )
    }

    /// The port of the get_result service.
    pub(crate) fn get_result(self: &Rc<Self>) -> MakeServerPort<GetResult<A>> {
        self.serve::<GetResult<A>, _, _, _, _>(
            |server| server.receive_result_request(),
            |server, id, response| server.send_result(id, response),
            ["read a result request", "send a result"],
        )
    }

    /// The port of the feedback publisher.
    pub(crate) fn feedback(self: &Rc<Self>) -> MakeWriterPort<FeedbackMessage<A>> {
        let endpoints = Rc::clone(self);
        Box::new(move |dds_node, _| {
            let server = endpoints.server(dds_node)?;
            let action = endpoints.action.clone();
            Ok(Box::new(move |message: &FeedbackMessage<A>| {
                server
                    .send_feedback(transcode(&message.goal_id)?, Wire(message.feedback.clone()))
                    .map_err(|e| dds_error(&action, "publish feedback", e))
            }))
        })
    }

    /// The port of the status publisher.
    pub(crate) fn status(self: &Rc<Self>) -> MakeWriterPort<GoalStatusArray> {
        let endpoints = Rc::clone(self);
        Box::new(move |dds_node, _| {
            let server = endpoints.server(dds_node)?;
            let action = endpoints.action.clone();
            Ok(Box::new(move |message: &GoalStatusArray| {
                server
                    .send_goal_statuses(transcode(message)?)
                    .map_err(|e| dds_error(&action, "publish the status", e))
            }))
        })
    }
}

/// The ros2-client action client behind one action client, made with its first endpoint.
pub(crate) struct ClientEndpoints<A: ActionType> {
    action: String,
    client: Made<RosClient<A>>,
}

impl<A: ActionType> ClientEndpoints<A> {
    /// The endpoints of a client of the action `action` (fully qualified), not made yet.
    pub(crate) fn new(action: &str) -> Rc<ClientEndpoints<A>> {
        Rc::new(ClientEndpoints {
            action: action.to_owned(),
            client: Made::new(action),
        })
    }

    fn client(&self, dds_node: &DdsNode) -> Result<Rc<RosClient<A>>> {
        self.client.get(|name| {
            let services = Qos::services().to_ros2();
            dds_node.node.borrow_mut().create_action_client(
                ServiceMapping::Enhanced,
                name,
                &type_name::<A>(),
                ActionClientQosPolicies {
                    goal_service: services.clone(),
                    result_service: services.clone(),
                    cancel_service: services,
                    feedback_subscription: feedback_qos().to_ros2(),
                    status_subscription: status_qos().to_ros2(),
                },
            )
        })
    }

    /// A client port on one of the client's service clients, its messages transcoded;
    /// `what` names its two operations in errors.
    fn call<S, Req, Resp>(
        self: &Rc<Self>,
        part: fn(&RosClient<A>) -> &ros2_client::Client<Req, Resp>,
        what: [&'static str; 2],
    ) -> MakeClientPort<S>
    where
        S: ServiceType,
        Req: ros2_client::Message + 'static,
        Resp: ros2_client::Message + 'static,
    {
        let endpoints = Rc::clone(self);
        Box::new(move |dds_node, _| {
            let client = endpoints.client(dds_node)?;
            let reader = Rc::clone(&client);
            let action = endpoints.action.clone();
            let action_too = action.clone();
            Ok(ClientPort {
                send: Box::new(move |request| {
                    part(&client)
                        .send_request(transcode(request)?)
                        .map_err(|e| dds_error(&action, what[0], e))
                }),
                receive: Box::new(move || {
                    part(&reader)
                        .receive_response()
                        .map_err(|e| dds_error(&action_too, what[1], e))?
                        .map(|(id, response)| Ok((id, transcode(&response)?)))
                        .transpose()
                }),
            })
        })
    }

    /// The port of the send_goal client.
    pub(crate) fn send_goal(self: &Rc<Self>) -> MakeClientPort<SendGoal<A>> {
        self.call::<SendGoal<A>, _, _>(
            |client| client.goal_client(),
            ["send a goal", "read a goal response"],
        )
    }

    /// The port of the cancel_goal client.
    pub(crate) fn cancel_goal(self: &Rc<Self>) -> MakeClientPort<CancelGoal> {
        self.call::<CancelGoal, _, _>(
            |client| client.cancel_client(),
            ["send a cancel request", "read a cancel response"],
        )
    }

    /// The port of the get_result client.
    pub(crate) fn get_result(self: &Rc<Self>) -> MakeClientPort<GetResult<A>> {
        self.call::<GetResult<A>, _, _>(
            |client| client.result_client(),
            ["request a result", "read a result"],
        )
    }

    /// The port of the feedback subscription.
    pub(crate) fn feedback(self: &Rc<Self>) -> MakeReaderPort<FeedbackMessage<A>> {
        let endpoints = Rc::clone(self);
        Box::new(move |dds_node, _| {
            let client = endpoints.client(dds_node)?;
            let action = endpoints.action.clone();
            Ok(Box::new(move || {
                client
                    .feedback_subscription()
                    .take()
                    .map_err(|e| dds_error(&action, "read feedback", e))?
                    .map(|(message, _info)| transcode(&message))
                    .transpose()
            }))
        })
    }

    /// The port of the status subscription.
    pub(crate) fn status(self: &Rc<Self>) -> MakeReaderPort<GoalStatusArray> {
        let endpoints = Rc::clone(self);
        Box::new(move |dds_node, _| {
            let client = endpoints.client(dds_node)?;
            let action = endpoints.action.clone();
            Ok(Box::new(move || {
                client
                    .status_subscription()
                    .take()
                    .map_err(|e| dds_error(&action, "read the status", e))?
                    .map(|(message, _info)| transcode(&message))
                    .transpose()
            }))
        })
    }
}
