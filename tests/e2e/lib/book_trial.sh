# The trial the e2e scripts run: a book-sized box (0.2 kg) and the five-finger grasp that lifts it.
# book_trial DIR: writes DIR/book.json (the scene) and DIR/book_grasp.json (the grasp file).
book_trial() {
  cat >"$1/book.json" <<'JSON'
{"object": {"procedural": "box", "params": {"size_x": 0.025, "size_y": 0.05, "size_z": 0.14}, "mass": 0.2}, "seed": 1}
JSON
  cat >"$1/book_grasp.json" <<'JSON'
{"hand": "five_finger",
 "wrist_path": [{"p": [-0.14, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]},
                {"p": [-0.04, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]}],
 "grasp": {"index_mcp": 0.5, "index_pip": 0.45, "middle_mcp": 0.5, "middle_pip": 0.45,
           "ring_mcp": 0.5, "ring_pip": 0.45, "little_mcp": 0.5, "little_pip": 0.45}}
JSON
}
