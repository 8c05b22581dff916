//! Tick cost of three tree shapes of built-in nodes, against the `bonsai-bt` crate on the
//! same shapes in the same run: (a) a Sequence of 1000 AlwaysSuccess, (b) a chain of 10
//! nested Sequences over one AlwaysSuccess, (c) a full binary tree of Sequences of depth 10
//! (1023 nodes, 512 AlwaysSuccess leaves). Target: at most 10 ns per node-tick on (a).
//!
//! A bonsai-bt tree that has finished must be reset with `reset_bt` before it can be ticked
//! again (it returns nothing otherwise), so its figures include that reset: it is the cost
//! of running a finished bonsai tree again, as every root tick here finishes.

use std::hint::black_box;

use bonsai_bt::{Action, BT, Behavior, Event, Sequence, Success, UpdateArgs};
use classical_bt::{Factory, NodeSpec, Status, Tree, TreeDocument};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn flat(n: usize) -> NodeSpec {
    NodeSpec::new("Sequence").children((0..n).map(|_| NodeSpec::new("AlwaysSuccess")))
}

fn chain(depth: usize) -> NodeSpec {
    (0..depth).fold(NodeSpec::new("AlwaysSuccess"), |inner, _| {
        NodeSpec::new("Sequence").child(inner)
    })
}

fn binary(depth: usize) -> NodeSpec {
    if depth == 1 {
        NodeSpec::new("AlwaysSuccess")
    } else {
        NodeSpec::new("Sequence").children([binary(depth - 1), binary(depth - 1)])
    }
}

fn bonsai_flat(n: usize) -> Behavior<()> {
    Sequence((0..n).map(|_| Action(())).collect())
}

fn bonsai_chain(depth: usize) -> Behavior<()> {
    (0..depth).fold(Action(()), |inner, _| Sequence(vec![inner]))
}

fn bonsai_binary(depth: usize) -> Behavior<()> {
    if depth == 1 {
        Action(())
    } else {
        Sequence(vec![bonsai_binary(depth - 1), bonsai_binary(depth - 1)])
    }
}

fn build(spec: NodeSpec) -> Tree {
    Factory::new()
        .build(TreeDocument::single("Bench", spec))
        .expect("benchmark tree builds")
}

fn shapes(c: &mut Criterion) {
    let cases: [(&str, NodeSpec, Behavior<()>); 3] = [
        ("a_sequence_of_1000", flat(1000), bonsai_flat(1000)),
        ("b_chain_of_10", chain(10), bonsai_chain(10)),
        ("c_binary_depth_10", binary(10), bonsai_binary(10)),
    ];
    for (name, spec, bonsai) in cases {
        let mut tree = build(spec);
        let nodes = tree.len() as u64;
        let mut group = c.benchmark_group(name);
        group.throughput(Throughput::Elements(nodes));
        group.bench_function("classical_bt", |b| {
            b.iter(|| {
                let status = tree.tick_once().expect("tick");
                assert_eq!(status, Status::Success);
                black_box(status)
            })
        });
        let mut bt = BT::new(bonsai, ());
        let event: Event = UpdateArgs { dt: 0.0 }.into();
        group.bench_function("bonsai_bt", |b| {
            b.iter(|| {
                let result = bt.tick(&event, &mut |args, _| (Success, args.dt));
                bt.reset_bt();
                black_box(result)
            })
        });
        group.finish();
    }
}

fn load(c: &mut Criterion) {
    let mut xml = String::from("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Big\"><Sequence>");
    for i in 0..9_999 {
        xml.push_str(&format!("<AlwaysSuccess name=\"leaf{i}\"/>"));
    }
    xml.push_str("</Sequence></BehaviorTree></root>");
    let factory = Factory::new();
    c.bench_function("load_xml_10000_nodes", |b| {
        b.iter(|| {
            let tree = factory.build_from_xml(&xml, "big").expect("loads");
            assert_eq!(tree.len(), 10_000);
            black_box(tree)
        })
    });
}

criterion_group!(benches, shapes, load);
criterion_main!(benches);
