// ppconv — a vector folder's files read and checked (levels/vectors.h writes them, README "Vector
// folders"): params.txt, meta.txt, stimulus.hex, expected.hex, bank<n>.hex. No SystemC: every
// field is checked here, before a simulation is elaborated (the replay, `ppconv vectors --check`),
// and the fuzz harness (fuzz/fuzz_vectors.cpp) reads folders with it alone.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ppconv {

struct VectorFolder {
  std::string dir;
  std::string params;                     // params.txt's line: Verilator -G options
  std::string scene, configuration;       // meta.txt (informative)
  size_t cycles = 0;                      // meta.txt: the lines of stimulus.hex and expected.hex
  int banks = 0;                          // meta.txt: bank0.hex .. bank<banks-1>.hex
  size_t bank_words = 0;                  // meta.txt: the lines of each bank file
  int base_w = 0, base_h = 0;             // meta.txt: the base plane
  size_t base_words = 0;                  // meta.txt: base_w * base_h
  std::vector<std::string> stimulus;      // 25 hex digits a line (the inputs of one edge)
  std::vector<std::string> expected;      // hex digits, one width (the outputs after one edge)
  std::vector<std::vector<uint16_t>> bank_data;  // per bank, bank_words voxel words
};

// Reads DIR; InputError(file, field, ...) for anything missing, malformed or inconsistent (a
// count that disagrees with a file's lines, a hex line of the wrong width, a number out of range).
VectorFolder read_vector_folder(const std::string& dir);

// The files read_vector_folder reads, in order (the bank files after these, bank0.hex ...).
const std::vector<std::string>& vector_folder_files();

}  // namespace ppconv
