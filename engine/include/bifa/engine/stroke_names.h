#pragma once
// The standard stroke names of cnchar-order's stroke table: 26 letters, five
// of which merge two names ("横撇|横钩"). The enum follows the letters a..z.
#include <array>
#include <optional>
#include <string_view>

namespace bifa::engine {

enum class StrokeClass : std::uint8_t {
  HengZheZhePie,      // a 横折折撇
  ShuWan,             // b 竖弯
  HengZhe,            // c 横折
  Dian2,              // d 点2
  HengPieHengGou,     // e 横撇|横钩
  Shu,                // f 竖
  ShuGou,             // g 竖钩
  ShuTi,              // h 竖提
  Ti,                 // i 提
  Heng,               // j 横
  Dian,               // k 点
  Na,                 // l 捺
  PieDian,            // m 撇点
  PieZhe,             // n 撇折
  HengXieGou,         // o 横斜钩
  HengZheTi,          // p 横折提
  HengZheZheZhe,      // q 横折折折
  HengZheGou,         // r 横折钩
  Pie,                // s 撇
  WanGou,             // t 弯钩
  ShuWanGou,          // u 竖弯钩
  HengZheZheWan,      // v 横折折|横折弯
  HengZheZheZheGou,   // w 横折折折钩|横撇弯钩
  ShuZhePieZheZhe,    // x 竖折撇|竖折折
  XieGouWoGou,        // y 斜钩|卧钩
  ShuZheZheGou,       // z 竖折折钩
};
inline constexpr int kStrokeClassCount = 26;

// Names spelled exactly as in cnchar-order's strokeTable.
inline constexpr std::array<std::string_view, kStrokeClassCount> kStrokeClassNames = {
    "横折折撇", "竖弯", "横折", "点2", "横撇|横钩", "竖", "竖钩", "竖提", "提", "横", "点", "捺", "撇点",
    "撇折", "横斜钩", "横折提", "横折折折", "横折钩", "撇", "弯钩", "竖弯钩", "横折折|横折弯",
    "横折折折钩|横撇弯钩", "竖折撇|竖折折", "斜钩|卧钩", "竖折折钩"};

inline std::string_view name(StrokeClass c) { return kStrokeClassNames[std::size_t(c)]; }
inline char letter(StrokeClass c) { return char('a' + int(c)); }
[[nodiscard]] std::optional<StrokeClass> strokeClassFromLetter(char letter);
std::optional<StrokeClass> strokeClassFromName(std::string_view name);

}  // namespace bifa::engine
