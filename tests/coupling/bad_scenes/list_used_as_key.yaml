# Bad scene: a list used as a mapping key (YAML's complex key), found by the scene fuzzer.
# expect-line: 6
# expect-key:
# expect-text: got a list or mapping used as a key
name: list_as_key
? [end_time_s, d0_m]
: 1.0
