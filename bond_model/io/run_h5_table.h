// A dataset that a command adds to its run.h5 beside what the engine writes (discharge: its
// metrics and time series under /discharge; compress: its curve), handed to the writer without
// HDF5 types. Every one carries its unit, as every dataset of run.h5 does (docs/output.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bpm {

struct RunH5Table {
  std::string path;                 // absolute HDF5 path of the dataset; missing groups are made
  bool integer = false;             // int64 `integers`, else float64 `values`
  std::vector<double> values;
  std::vector<long long> integers;
  std::vector<std::size_t> shape;   // {} a scalar (one value), {n} a column, {n, 3} rows of 3
  std::string units;                // SI; "1" for counts, indices, codes and fractions
  std::string meaning;              // optional attribute `meaning` (what the codes stand for)

  static RunH5Table Column(std::string path, std::vector<double> v, std::string units);
  static RunH5Table IntColumn(std::string path, std::vector<long long> v, std::string units);
  static RunH5Table Scalar(std::string path, double v, std::string units);
  static RunH5Table IntScalar(std::string path, long long v, std::string units);
};

}  // namespace bpm
