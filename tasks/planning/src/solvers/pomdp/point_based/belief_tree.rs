//! The offline solver's belief tree, as SARSOP keeps it: every belief the search reached,
//! stored once (equal beliefs share a node), with its successors under each action once
//! expanded and its cached lower and upper bounds, so that a trial through known beliefs
//! neither repeats their Bayes updates nor evaluates the bounds over all vectors and points
//! again.

use std::collections::HashMap;
use std::hash::{DefaultHasher, Hash, Hasher};

use crate::solvers::pomdp::alpha::LowerCache;
use crate::solvers::pomdp::belief::DiscreteBelief;
use crate::solvers::pomdp::sawtooth::UpperCache;

/// One belief of the tree.
#[derive(Debug, Clone)]
pub(super) struct Node {
    /// The belief.
    pub belief: DiscreteBelief,
    /// Its lower bound as last computed.
    pub lower: LowerCache,
    /// Its upper bound as last computed.
    pub upper: UpperCache,
    /// Per action, once expanded.
    pub branches: Option<Vec<Branch>>,
}

/// What one action leads to from a node.
#[derive(Debug, Clone)]
pub(super) struct Branch {
    /// The expected immediate reward.
    pub reward: f64,
    /// The observations of positive probability, ordered by observation.
    pub outcomes: Vec<Outcome>,
}

/// One observation after an action, and the node of the updated belief.
#[derive(Debug, Clone, Copy)]
pub(super) struct Outcome {
    /// The observation.
    pub observation: usize,
    /// Its probability.
    pub probability: f64,
    /// The node of the updated belief.
    pub node: usize,
}

/// The nodes, with an index from belief to node.
#[derive(Debug, Default)]
pub(super) struct BeliefTree {
    nodes: Vec<Node>,
    /// Hash of a belief's entries to the nodes with that hash.
    index: HashMap<u64, Vec<usize>>,
}

fn key(belief: &DiscreteBelief) -> u64 {
    let mut h = DefaultHasher::new();
    for &(s, p) in belief.entries() {
        s.hash(&mut h);
        p.to_bits().hash(&mut h);
    }
    h.finish()
}

impl BeliefTree {
    /// The node of `belief`, `None` when the tree has none.
    pub fn find(&self, belief: &DiscreteBelief) -> Option<usize> {
        self.index
            .get(&key(belief))?
            .iter()
            .copied()
            .find(|&i| self.nodes[i].belief == *belief)
    }

    /// Adds a node for `belief`, which the tree must not hold yet, with its bounds.
    pub fn add(&mut self, belief: DiscreteBelief, lower: LowerCache, upper: UpperCache) -> usize {
        let id = self.nodes.len();
        self.index.entry(key(&belief)).or_default().push(id);
        self.nodes.push(Node {
            belief,
            lower,
            upper,
            branches: None,
        });
        id
    }

    /// The node `id`.
    pub fn node(&self, id: usize) -> &Node {
        &self.nodes[id]
    }

    /// The node `id`, to update.
    pub fn node_mut(&mut self, id: usize) -> &mut Node {
        &mut self.nodes[id]
    }

    /// Every node.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The outcome `k` of action `action` at the expanded node `id`.
    pub fn outcome(&self, id: usize, action: usize, k: usize) -> Outcome {
        self.branches(id)[action].outcomes[k]
    }

    /// The branches of the expanded node `id`.
    pub fn branches(&self, id: usize) -> &[Branch] {
        self.nodes[id]
            .branches
            .as_deref()
            .expect("the node was expanded")
    }
}
