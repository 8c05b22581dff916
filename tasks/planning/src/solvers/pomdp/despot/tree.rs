//! The sparse belief tree of a DESPOT search: belief nodes and action nodes in two vectors,
//! linked by index, and the bounds each node backs up from its children, regularized as in
//! AR-DESPOT (a belief node takes the better of its default policy and its best action
//! minus lambda).

use crate::solvers::pomdp::bounds::Particle;

/// A belief node: the particles of the scenarios that share one history.
pub(super) struct VNode<S> {
    pub(super) particles: Vec<Particle<S>>,
    /// Steps from the root.
    pub(super) depth: usize,
    /// The share of all scenarios that reach this node.
    pub(super) weight: f64,
    /// The bounds of the node's value, summed over its scenarios and divided by the number
    /// of all scenarios (as every bound of the tree).
    pub(super) lower: f64,
    pub(super) upper: f64,
    /// The default policy's value, the lower bound before any expansion.
    pub(super) default_lower: f64,
    /// The default policy's first action from this node and the rollout values of the
    /// nodes it leads to (in observation first-seen order), when they are exactly what
    /// those nodes' own rollouts would give.
    pub(super) default_children: Option<(usize, Vec<f64>)>,
    pub(super) children: Vec<usize>,
    pub(super) parent: Option<usize>,
}

/// An action node: one action taken from a belief node, with a belief node per observation.
pub(super) struct QNode<O> {
    pub(super) parent: usize,
    /// The immediate reward, summed over the scenarios and divided by their number.
    pub(super) reward: f64,
    /// The belief node reached for each observation, in first-seen order.
    pub(super) children: Vec<(O, usize)>,
    pub(super) lower: f64,
    pub(super) upper: f64,
}

/// The nodes of one search, the root first.
pub(super) struct Tree<S, O> {
    pub(super) vnodes: Vec<VNode<S>>,
    pub(super) qnodes: Vec<QNode<O>>,
    gamma: f64,
    lambda: f64,
}

impl<S, O> Tree<S, O> {
    /// An empty tree for discount `gamma` and regularization `lambda`.
    pub(super) fn new(gamma: f64, lambda: f64) -> Self {
        Tree {
            vnodes: Vec::new(),
            qnodes: Vec::new(),
            gamma,
            lambda,
        }
    }

    /// The root belief node.
    pub(super) fn root(&self) -> &VNode<S> {
        &self.vnodes[0]
    }

    /// The root's action with the best lower bound (the first of equal ones).
    pub(super) fn best_root_action(&self) -> usize {
        self.root()
            .children
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (a, &q)| {
                let l = self.qnodes[q].lower;
                if l > best.1 { (a, l) } else { best }
            })
            .0
    }

    /// Updates the bounds of belief node `v` and of every node above it.
    pub(super) fn backup(&mut self, v: usize) {
        let mut current = Some(v);
        while let Some(node) = current {
            self.update_vnode(node);
            current = self.vnodes[node].parent.map(|q| {
                self.update_qnode(q);
                self.qnodes[q].parent
            });
        }
    }

    /// An action node's bounds: its reward plus the discounted bounds of its children.
    pub(super) fn update_qnode(&mut self, q: usize) {
        let (mut lower, mut upper) = (0.0, 0.0);
        for &(_, c) in &self.qnodes[q].children {
            lower += self.vnodes[c].lower;
            upper += self.vnodes[c].upper;
        }
        let node = &mut self.qnodes[q];
        node.lower = node.reward + self.gamma * lower;
        node.upper = node.reward + self.gamma * upper;
    }

    /// A belief node's bounds from its action nodes, each paying lambda (scaled to the
    /// node's depth) for leaving the default policy.
    pub(super) fn update_vnode(&mut self, v: usize) {
        if self.vnodes[v].children.is_empty() {
            return;
        }
        let penalty = if self.lambda > 0.0 {
            self.lambda / self.gamma.powi(self.vnodes[v].depth as i32)
        } else {
            0.0
        };
        let mut lower = self.vnodes[v].default_lower;
        let mut upper = f64::NEG_INFINITY;
        for &q in &self.vnodes[v].children {
            lower = lower.max(self.qnodes[q].lower - penalty);
            upper = upper.max(self.qnodes[q].upper - penalty);
        }
        let node = &mut self.vnodes[v];
        node.lower = lower;
        node.upper = upper.max(lower);
    }
}
