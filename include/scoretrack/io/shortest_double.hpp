#pragma once
// The text std::to_chars(first, last, double) writes (no format: the shortest digits that read back to
// the same double, fixed or scientific, whichever is shorter, fixed on a tie), about twice as fast:
// fmt's Dragonbox finds the digits, the layout is done here. Output files are mostly numbers, so this is
// much of what writing them costs.
namespace scoretrack::io {

// Writes finite `v` at `out` (room for 32 characters); returns the end. Same bytes as std::to_chars.
char* write_shortest(char* out, double v);

}  // namespace scoretrack::io
