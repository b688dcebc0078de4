// block_rotation.h (private to coopt::core): moving a block of columns (or rows) past its
// neighbour in place, without scratch, so that const adapters need no mutable workspace.
#pragma once

#include <Eigen/Core>

namespace coopt::detail {

/// Reverses columns [first, last) of m by swaps.
template <typename Matrix>
void reverseColumns(Matrix& m, int first, int last) {
  for (int i = first, j = last - 1; i < j; ++i, --j) m.col(i).swap(m.col(j));
}

/// Columns [first, middle) and [middle, last) of m change places, each block keeping its
/// order (std::rotate by three reversals).
template <typename Matrix>
void rotateColumns(Matrix& m, int first, int middle, int last) {
  reverseColumns(m, first, middle);
  reverseColumns(m, middle, last);
  reverseColumns(m, first, last);
}

/// The same for rows.
template <typename Matrix>
void rotateRows(Matrix& m, int first, int middle, int last) {
  auto t = m.transpose();
  rotateColumns(t, first, middle, last);
}

}  // namespace coopt::detail
