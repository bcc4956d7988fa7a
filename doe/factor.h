// Experiment factors of a design: continuous (a natural range mapped to coded -1..+1) or
// categorical (named levels coded equally spaced from -1 to +1, e.g. arc/scoop/trapezoid ->
// -1/0/+1 as in the paper's Table 3). Parsing of the command-line factor specs and of a coding
// table (experiments_data/table3_factor_coding.csv) lives here too.
#pragma once

#include <string>
#include <vector>

#include "doe/table.h"

namespace bpm::doe {

enum class FactorKind { kContinuous, kCategorical };

struct Factor {
  std::string name;         // symbol and column name, e.g. "X1" or "speed"
  std::string description;  // optional long name for reports, e.g. "GW speed"
  std::string unit;         // optional unit for reports, e.g. "r/min"
  FactorKind kind = FactorKind::kContinuous;
  double low = -1.0;                // continuous: natural value at coded -1
  double high = 1.0;                // continuous: natural value at coded +1
  int levels = 3;                   // number of levels a full factorial uses (>= 2)
  std::vector<std::string> labels;  // categorical: level names, in coded order

  bool categorical() const { return kind == FactorKind::kCategorical; }
  // Coded value of level i of `levels` equally spaced levels on [-1, 1].
  double LevelCoded(int i) const;
  // Continuous: low + (coded + 1) (high - low) / 2. Categorical: the coded value itself.
  double ToNatural(double coded) const;
  // Level whose coded value is nearest (categorical factors).
  int NearestLevel(double coded) const;
  // Natural value as text: a number (6 significant digits) for continuous factors, the level name
  // for categorical ones (the nearest level, with the coded value when it is not exactly a level).
  std::string NaturalText(double coded) const;
  // "name (unit)" or "description (unit)" for axis labels; a unit "deg" shows as "°".
  std::string Label() const;
};

// "NAME:LOW:HIGH[:LEVELS]" (continuous) or "NAME:a,b,c" (categorical). Throws kInput.
Factor ParseFactorSpec(const std::string& spec);

// A coding table with columns factor,name,unit,coded,value: one row per factor level. A factor
// whose values are all numbers is continuous (coded -1 and +1 must be present and the other
// levels must lie on the line between them); otherwise it is categorical with its levels in
// coded order, equally spaced on [-1, 1]. Throws kInput naming file, line and column.
std::vector<Factor> FactorsFromCodingTable(const CsvTable& table);

// Writes the inverse: one row per level (continuous factors: `levels` levels).
std::string CodingTableCsv(const std::vector<Factor>& factors);

}  // namespace bpm::doe
