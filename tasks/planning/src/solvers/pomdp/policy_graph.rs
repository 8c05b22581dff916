//! Policy graphs: the contingent plan extracted from an offline solution. Nodes hold an
//! action (the plan's operator), edges are labelled with observations, and cycles are
//! allowed (Tiger's plan returns to its root after opening a door). Extraction follows the
//! policy from the initial belief, branches on every observation above a probability
//! threshold, merges beliefs that are equal within a tolerance (or, optionally, that map
//! to the same alpha vector) and caps depth and branching; a node cut by the cap has no
//! action.

use std::collections::VecDeque;
use std::fmt::Write as _;

use super::alpha::AlphaSet;
use super::belief::DiscreteBelief;
use super::model::DiscreteModel;

/// Settings of the extraction.
#[derive(Debug, Clone, PartialEq)]
pub struct GraphConfig {
    /// Observations at most this likely are not branched on.
    pub observation_threshold: f64,
    /// Two beliefs whose probabilities all differ by at most this are one node.
    pub belief_tolerance: f64,
    /// Whether beliefs whose best alpha vector is the same are one node.
    pub merge_same_alpha: bool,
    /// Nodes deeper than this are left without an action.
    pub max_depth: usize,
    /// At most this many (most likely) observation edges per node.
    pub max_branching: usize,
    /// At most this many nodes.
    pub max_nodes: usize,
}

impl Default for GraphConfig {
    fn default() -> Self {
        GraphConfig {
            observation_threshold: 1e-6,
            belief_tolerance: 1e-6,
            merge_same_alpha: false,
            max_depth: 50,
            max_branching: 64,
            max_nodes: 10_000,
        }
    }
}

/// One node of a policy graph.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyNode {
    /// The action to execute, `None` where the depth or size cap cut the plan.
    pub action: Option<usize>,
    /// The belief the node stands for (the first one that reached it).
    pub belief: DiscreteBelief,
    /// Index of the alpha vector the action comes from.
    pub alpha: usize,
    /// Number of actions from the start to the node's first visit.
    pub depth: usize,
    /// Outgoing edges `(observation, node)`, ordered by observation.
    pub edges: Vec<(usize, usize)>,
}

/// A contingent plan: start at node 0, execute its action, follow the edge of the observation
/// received, repeat.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyGraph {
    nodes: Vec<PolicyNode>,
    action_names: Vec<String>,
    observation_names: Vec<String>,
}

impl PolicyGraph {
    /// Extracts the plan of `alphas` from the initial belief of `model`.
    pub fn extract<M: DiscreteModel + ?Sized>(
        model: &M,
        alphas: &AlphaSet,
        config: &GraphConfig,
    ) -> Self {
        let root = DiscreteBelief::initial(model);
        let mut nodes: Vec<PolicyNode> = Vec::new();
        let mut queue = VecDeque::new();
        let new_node = |nodes: &mut Vec<PolicyNode>, belief: DiscreteBelief, depth: usize| {
            let alpha = alphas.best(&belief).0;
            nodes.push(PolicyNode {
                action: None,
                belief,
                alpha,
                depth,
                edges: Vec::new(),
            });
            nodes.len() - 1
        };
        new_node(&mut nodes, root, 0);
        queue.push_back(0);
        while let Some(id) = queue.pop_front() {
            if nodes[id].depth >= config.max_depth {
                continue;
            }
            let action = alphas.vectors()[nodes[id].alpha].action;
            nodes[id].action = Some(action);
            let mut successors: Vec<(usize, f64, DiscreteBelief)> = nodes[id]
                .belief
                .successors(model, action)
                .into_iter()
                .filter(|(_, p, _)| *p > config.observation_threshold)
                .collect();
            successors.sort_by(|x, y| y.1.total_cmp(&x.1));
            successors.truncate(config.max_branching);
            successors.sort_by_key(|x| x.0);
            let mut edges = Vec::with_capacity(successors.len());
            for (o, _, belief) in successors {
                let alpha = alphas.best(&belief).0;
                let existing = nodes.iter().position(|n| {
                    (config.merge_same_alpha && n.alpha == alpha)
                        || n.belief.max_difference(&belief) <= config.belief_tolerance
                });
                let target = match existing {
                    Some(t) => t,
                    None if nodes.len() < config.max_nodes => {
                        let depth = nodes[id].depth + 1;
                        let t = new_node(&mut nodes, belief, depth);
                        queue.push_back(t);
                        t
                    }
                    None => continue,
                };
                edges.push((o, target));
            }
            nodes[id].edges = edges;
        }
        PolicyGraph {
            nodes,
            action_names: (0..model.num_actions())
                .map(|a| model.action_name(a))
                .collect(),
            observation_names: (0..model.num_observations())
                .map(|o| model.observation_name(o))
                .collect(),
        }
    }

    /// The nodes; node 0 is the start.
    pub fn nodes(&self) -> &[PolicyNode] {
        &self.nodes
    }

    /// The start node (always 0).
    pub fn start(&self) -> usize {
        0
    }

    /// The action of `node`, `None` at a node cut by the caps.
    pub fn action(&self, node: usize) -> Option<usize> {
        self.nodes[node].action
    }

    /// The name of an action.
    pub fn action_name(&self, action: usize) -> &str {
        &self.action_names[action]
    }

    /// The name of an observation.
    pub fn observation_name(&self, observation: usize) -> &str {
        &self.observation_names[observation]
    }

    /// The node reached from `node` on `observation`, `None` without such an edge.
    pub fn next(&self, node: usize, observation: usize) -> Option<usize> {
        self.nodes[node]
            .edges
            .iter()
            .find(|&&(o, _)| o == observation)
            .map(|&(_, t)| t)
    }

    /// The graph in Graphviz DOT: nodes labelled with actions, edges with observations.
    pub fn to_dot(&self) -> String {
        let mut out = String::from("digraph policy {\n  rankdir=LR;\n");
        for (i, node) in self.nodes.iter().enumerate() {
            let label = node
                .action
                .map_or("(cut)", |a| self.action_names[a].as_str());
            let shape = if i == 0 { "doublecircle" } else { "ellipse" };
            let _ = writeln!(out, "  n{i} [label=\"{}\", shape={shape}];", escape(label));
            for &(o, t) in &node.edges {
                let _ = writeln!(
                    out,
                    "  n{i} -> n{t} [label=\"{}\"];",
                    escape(&self.observation_names[o])
                );
            }
        }
        out.push_str("}\n");
        out
    }
}

fn escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}
