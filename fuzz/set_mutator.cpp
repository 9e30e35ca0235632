// Structure-aware mutation of --set inputs (LLVMFuzzerCustomMutator): lines PATH=VALUE whose
// paths are the configuration's leaves (or near misses: a typo, an index past the end, a group)
// and whose values are edge values or the baseline's; libFuzzer's byte mutation now and then.

#include <cstring>
#include <random>
#include <sstream>
#include <vector>

#include "fuzz/mutation_support.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  using namespace dctsync::fuzz;
  std::minstd_rand random(seed);
  if (random() % 8 == 0) return LLVMFuzzerMutate(data, size, max_size);
  std::vector<std::string> lines;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const auto& paths = BaselineLeafPaths();
  std::string path = paths[random() % paths.size()];
  switch (random() % 6) {
    case 0: path = path.substr(0, path.rfind('.')); break;                        // a group
    case 1: path[random() % path.size()] ^= 1; break;                             // a typo
    case 2: path += "[" + std::to_string(random() % 4) + "]"; break;              // an index
    default: break;
  }
  const auto value = random() % 2 ? EdgeValue(random, BaselineAt(path)) : BaselineAt(path);
  const std::string line = path + "=" + (value.is_string() && random() % 2 ? value.get<std::string>() : value.dump());
  if (lines.empty() || random() % 3 == 0) lines.push_back(line);
  else lines[random() % lines.size()] = line;
  if (lines.size() > 1 && random() % 4 == 0) lines.erase(lines.begin() + static_cast<long>(random() % lines.size()));
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  if (text.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, text.data(), text.size());
  return text.size();
}
