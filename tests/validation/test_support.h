#pragma once
// Helpers for the validation tests: grids from CSV text.
#include "bifa/grids/csv.h"

#include <string>

namespace bifa::validation::test {

inline const std::string kHeader =
    "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE\n";

inline grids::Grid gridOf(const std::string& body, const std::string& name = "t") {
  return grids::importCsv(kHeader + body, name + ".csv", name).grid;
}

}  // namespace bifa::validation::test
