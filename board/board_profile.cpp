#include "board/board_profile.hpp"

#include <fstream>
#include <iterator>

#include "board/rpi4/board_constants.hpp"
#include "board/rpi5/board_constants.hpp"

namespace stridecam::board {
namespace {
constexpr const BoardProfile* kBoards[] = {&rpi4::kProfile, &rpi5::kProfile};
}

const BoardProfile* find_board(std::string_view name) {
  for (const BoardProfile* b : kBoards)
    if (b->name == name) return b;
  return nullptr;
}

const BoardProfile* detect_board(const std::string& model_path) {
  std::ifstream in(model_path, std::ios::binary);
  const std::string model((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const BoardProfile* b : kBoards)
    if (model.rfind(b->model_prefix, 0) == 0) return b;
  return nullptr;
}

}  // namespace stridecam::board
