#include "bifa/engine/clips_contract.h"

#include <charconv>

namespace bifa::engine {

std::string shortestNumber(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string clipsTemplates() {
  std::string out = "(deftemplate segment\n  (slot id (type INTEGER))";
  for (const AttributeSpec& s : kAttributeSchema) {
    out += "\n  (slot ";
    out += s.name;
    switch (s.type) {
      case AttrType::Real: out += " (type NUMBER))"; break;
      case AttrType::Integer: out += " (type INTEGER))"; break;
      default: out += " (type SYMBOL))"; break;
    }
  }
  out += ")\n(deftemplate conclusion\n  (slot segment (type INTEGER))\n  (slot style (type SYMBOL))\n"
         "  (slot rule (type STRING)))\n";
  return out;
}

std::string clipsFact(int id, const SegmentAttributes& a) {
  std::string out = "(segment (id " + std::to_string(id) + ")";
  for (const AttributeSpec& s : kAttributeSchema) {
    out += " (";
    out += s.name;
    out += ' ';
    if (s.type == AttrType::Real || s.type == AttrType::Integer)
      out += shortestNumber(a.number(s.id));
    else
      out += a.symbol(s.id);
    out += ')';
  }
  out += ')';
  return out;
}

}  // namespace bifa::engine
