#!/usr/bin/env python3
"""Evaluates scripts in BehaviorTree.CPP 4.8.2 (through behaviortreepy 0.1.4).

Reads one script per line from stdin; for each, builds a tree whose only node is
<Script code="SCRIPT"/>, ticks it once and prints one line: the value of the blackboard
entry `r` as BehaviorTree.CPP converts it to a string, or `error` if the script does not
parse or fails while ticking, or `unset` if it ran but left `r` empty.

Use: python btcpp_eval.py < scripts.txt
"""
import sys
from xml.sax.saxutils import quoteattr

import behaviortreepy as bt


def evaluate(script):
    factory = bt.BehaviorTreeFactory()
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="Main">'
           f'<Script code={quoteattr(script)}/></BehaviorTree></root>')
    try:
        tree = factory.create_tree_from_text(xml)
        tree.tick_once()
    except Exception:  # BehaviorTree.CPP reports every script error as an exception
        return "error"
    board = tree.root_blackboard()
    if "r" not in board.get_keys():
        return "unset"
    try:
        return board.get_string("r")
    except Exception:
        return "error"


if __name__ == "__main__":
    for line in sys.stdin:
        print(evaluate(line.rstrip("\n")), flush=True)
