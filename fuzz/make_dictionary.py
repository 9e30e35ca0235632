#!/usr/bin/env python3
"""Writes the libFuzzer dictionary of every configuration key and string value to stdout.

Usage: dctsync config --dump | python3 fuzz/make_dictionary.py > fuzz/config.dict
(tests/apps/fuzz_dictionary_test.cpp checks that the committed dictionary is complete.)
"""
import json
import sys


def walk(node, keys, strings):
    if isinstance(node, dict):
        for key, value in node.items():
            keys.add(key)
            walk(value, keys, strings)
    elif isinstance(node, list):
        for value in node:
            walk(value, keys, strings)
    elif isinstance(node, str):
        strings.add(node)


def quoted(text):
    return '"' + json.dumps(text, ensure_ascii=False)[1:-1] + '"'


keys, strings = set(), set()
walk(json.load(sys.stdin), keys, strings)
print("# Every key and string value of `dctsync config --dump` (fuzz/make_dictionary.py), and JSON tokens.")
for key in sorted(keys):
    print(quoted('"' + key + '"'))
for text in sorted(strings - {""}):
    print(quoted('"' + text + '"'))
for token in ["{", "}", "[", "]", ":", ",", "null", "true", "false", "1e999", "-0", "\\u0000", "=", "[0]", "."]:
    print(quoted(token))
