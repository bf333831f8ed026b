// The parameter half of a backward pass, held back until a whole batch's
// rows are there.
//
// A layer's backward is two halves: the input gradient, which is a function
// of each row alone (attention: of each sequence), and the parameter
// gradients, which sum over every row of the batch (dW += dyᵀ·x). A batch
// cut into groups of whole sequences can run the input half group by group,
// each group one task on the pool through every layer, with two joins per
// pass instead of one per product (core/parallel.h: on a contended machine
// each join waits a time slice). The parameter half then runs once over the
// whole batch's rows, each group's in order, exactly as an ungrouped
// backward would sum them: the same products over the same rows give the
// same bits.
//
// A GradTerm is one parameter half waiting: the layer's accumulate over an
// input x (or LayerNorm's x̂; none for positions) and the dy its input half
// took, both matrices a group's cache keeps until the pass is over.
#pragma once
#include <functional>
#include <vector>

#include "core/check.h"
#include "core/parallel.h"
#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
struct GradTerm {
  std::function<void(const Matrix<T>& x, const Matrix<T>& dy, int batch)> accumulate;
  const Matrix<T>* x = nullptr;  // null: the term takes dy alone
  const Matrix<T>* dy = nullptr;
};

template <class Layer, typename T>
GradTerm<T> grad_term(Layer& layer, const Matrix<T>* x, const Matrix<T>* dy) {
  return {[&layer](const Matrix<T>& xs, const Matrix<T>& dys, int) { layer.accumulate_grads(xs, dys); }, x, dy};
}

// `groups[g]` the terms of group g (the same layers in the same order for
// every group); `batch` the sequences of all groups together. Each term runs
// once, as one task, over the rows of all groups in group order; `rows`
// keeps the stacked copies between calls. One group runs its terms on its
// own matrices.
template <typename T>
void accumulate_grad_terms(const std::vector<std::vector<GradTerm<T>>>& groups, int batch, std::vector<Matrix<T>>& rows) {
  if (groups.empty()) return;
  const size_t terms = groups[0].size();
  for (const auto& g : groups) STRIDER_CHECK(g.size() == terms, "every group of a batch holds the same gradient terms");
  rows.resize(2 * terms);
  auto stacked = [&](size_t j, const Matrix<T>* GradTerm<T>::*m, Matrix<T>& out) -> const Matrix<T>& {
    if (groups.size() == 1) return *(groups[0][j].*m);
    Eigen::Index n = 0;
    for (const auto& g : groups) n += (g[j].*m)->rows();
    out.resize(n, (groups[0][j].*m)->cols());
    n = 0;
    for (const auto& g : groups) {
      out.middleRows(n, (g[j].*m)->rows()) = *(g[j].*m);
      n += (g[j].*m)->rows();
    }
    return out;
  };
  parallel_for(long(terms), 1, [&](long j0, long) {
    const size_t j = size_t(j0);
    static const Matrix<T> none;
    const Matrix<T>& x = groups[0][j].x ? stacked(j, &GradTerm<T>::x, rows[2 * j]) : none;
    const Matrix<T>& dy = stacked(j, &GradTerm<T>::dy, rows[2 * j + 1]);
    groups[0][j].accumulate(x, dy, batch);
  });
}

}  // namespace strider::nn
