#!/usr/bin/env python3
"""Compare classical_bt with BehaviorTree.CPP 4.8.2 on random trees of scripted leaves.

Each seed makes one random tree of the control nodes, decorators, loops, switches and
SetBlackboard over TestAction/TestCondition leaves whose outcomes include K (skipped). The
tree is run for 10 ticks in BehaviorTree.CPP (through btcpp_trace.py, next to this file)
and in classical_bt (`harness bt trace`); the traces must be equal. Trees that
BehaviorTree.CPP refuses or throws on are left out. A mismatching tree is written to
--keep, ready to become a conformance case once its trace is regenerated.

Needs what btcpp_trace.py needs, and a built harness:

    target/btcpp/bin/python baselines/classical_bt/tests/conformance/btcpp_compare_random.py \\
        --harness target/debug/harness --seed 1 --count 500
"""

import argparse
import pathlib
import random
import subprocess
import sys
import tempfile

from btcpp_trace import TICKS, run

CONTROLS = ["Sequence", "ReactiveSequence", "SequenceWithMemory", "Fallback", "ReactiveFallback"]
SIMPLE_DECORATORS = ["Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure"]
KINDS = CONTROLS + SIMPLE_DECORATORS + [
    "Parallel", "ParallelAll", "IfThenElse", "WhileDoElse", "RetryUntilSuccessful", "Repeat",
    "RunOnce", "Switch2", "LoopString", "SwitchOnLoop", "Timeout", "SetBlackboard",
]


class Generator:
    """Random trees from one seed; leaf names are L0, L1, ... in document order."""

    def __init__(self, seed):
        self.random = random.Random(seed)
        self.leaves = 0

    def leaf(self, condition=False, skippable=True):
        r = self.random
        letters = ("SF" if condition else "SFR") + ("K" if skippable else "")
        outcomes = ",".join(r.choice(letters) for _ in range(r.randint(1, 5)))
        name = f"L{self.leaves}"
        self.leaves += 1
        tag = "TestCondition" if condition else "TestAction"
        return f'<{tag} name="{name}" outcomes="{outcomes}"/>'

    def children(self, depth, count):
        return "".join(self.node(depth - 1) for _ in range(count))

    def node(self, depth):
        r = self.random
        if depth == 0 or r.random() < 0.3:
            return self.leaf(condition=r.random() < 0.3)
        kind = r.choice(KINDS)
        if kind in CONTROLS:
            return f"<{kind}>{self.children(depth, r.randint(1, 3))}</{kind}>"
        if kind in SIMPLE_DECORATORS:
            return f"<{kind}>{self.children(depth, 1)}</{kind}>"
        if kind == "Parallel":
            n = r.randint(1, 3)
            success, failure = r.choice([-1, 1, n]), r.choice([-1, 1, n])
            body = self.children(depth, n)
            return f'<Parallel success_count="{success}" failure_count="{failure}">{body}</Parallel>'
        if kind == "ParallelAll":
            n = r.randint(1, 3)
            body = self.children(depth, n)
            return f'<ParallelAll max_failures="{r.choice([-1, 1, n])}">{body}</ParallelAll>'
        if kind in ("IfThenElse", "WhileDoElse"):
            # A skipped condition is an error in both engines, so conditions never skip.
            condition = self.leaf(condition=True, skippable=False)
            return f"<{kind}>{condition}{self.children(depth, r.randint(1, 2))}</{kind}>"
        if kind == "RetryUntilSuccessful":
            body = self.children(depth, 1)
            return f'<RetryUntilSuccessful num_attempts="{r.randint(1, 3)}">{body}</RetryUntilSuccessful>'
        if kind == "Repeat":
            return f'<Repeat num_cycles="{r.randint(1, 3)}">{self.children(depth, 1)}</Repeat>'
        if kind == "RunOnce":
            skip = r.choice(["", ' then_skip="false"', ' then_skip="true"'])
            return f"<RunOnce{skip}>{self.children(depth, 1)}</RunOnce>"
        if kind == "Switch2":
            variable = r.choice("123")
            body = self.children(depth, 3)
            return f'<Switch2 variable="{variable}" case_1="1" case_2="2">{body}</Switch2>'
        if kind == "LoopString":
            queue = ";".join(r.choice("123") for _ in range(r.randint(0, 3)))
            empty = r.choice(["SUCCESS", "FAILURE", "SKIPPED"])
            body = self.children(depth, 1)
            return f'<LoopString queue="{queue}" value="{{v}}" if_empty="{empty}">{body}</LoopString>'
        if kind == "SwitchOnLoop":
            body = self.children(depth, 3)
            return f'<Switch2 variable="{{v}}" case_1="1" case_2="2">{body}</Switch2>'
        if kind == "Timeout":
            return f'<Timeout msec="100000">{self.children(depth, 1)}</Timeout>'
        value = r.choice("123")
        body = self.children(depth, 1)
        return f'<Sequence><SetBlackboard value="{value}" output_key="v"/>{body}</Sequence>'


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--harness", required=True, help="the harness binary")
    parser.add_argument("--seed", type=int, default=1, help="first seed")
    parser.add_argument("--count", type=int, default=300, help="number of seeds")
    parser.add_argument("--keep", default="mismatches", help="folder for mismatching trees")
    args = parser.parse_args()
    compared = mismatches = 0
    with tempfile.TemporaryDirectory() as scratch:
        for seed in range(args.seed, args.seed + args.count):
            body = Generator(seed).node(4)
            xml = f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>\n'
            try:
                expected = "".join(line + "\n" for line in run(xml, TICKS))
            except RuntimeError:
                continue
            path = pathlib.Path(scratch) / f"seed{seed}.xml"
            path.write_text(xml)
            ours = subprocess.run(
                [args.harness, "bt", "trace", str(path), "--ticks", str(TICKS)],
                capture_output=True,
                text=True,
                check=False,
            )
            compared += 1
            if ours.stdout != expected:
                mismatches += 1
                keep = pathlib.Path(args.keep)
                keep.mkdir(parents=True, exist_ok=True)
                (keep / path.name).write_text(xml)
                print(f"seed {seed}: traces differ (tree kept in {keep / path.name})")
    print(f"compared={compared} mismatches={mismatches}")
    sys.exit(1 if mismatches else 0)


if __name__ == "__main__":
    main()
