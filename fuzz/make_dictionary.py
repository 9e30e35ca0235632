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


def entry(token):
    """Returns `token` as a libFuzzer dictionary entry: printable ASCII as is, \\ and \" escaped, other bytes \\xNN."""
    out = ""
    for byte in token.encode("utf-8"):
        char = chr(byte)
        out += "\\" + char if char in '\\"' else char if 0x20 <= byte < 0x7F else "\\x%02X" % byte
    return '"' + out + '"'


def json_string(text):
    return json.dumps(text, ensure_ascii=False)


keys, strings = set(), set()
walk(json.load(sys.stdin), keys, strings)
print("# Every key and string value of `dctsync config --dump` (fuzz/make_dictionary.py), and JSON tokens.")
for key in sorted(keys):
    print(entry(json_string(key)))
for text in sorted(strings - {""}):
    print(entry(json_string(text)))
for token in ["{", "}", "[", "]", ":", ",", "null", "true", "false", "1e999", "-0", "\\u0000", "=", "[0]", "."]:
    print(entry(token))
