#include "boomer_amg.hpp"

#include <mpi.h>

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>  // the local data of a vector, to copy in and out without index lists

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "froude/core/parallel/communicator.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

void check(HYPRE_Int status, const char* call) {
    if (status != 0) {
        HYPRE_ClearAllErrors();
        throw NumericalError(std::string("hypre: ") + call + " failed (error code " + std::to_string(status) + ")");
    }
}

/// hypre is built with MPI: MPI is started once (ensure_mpi), then hypre.
void ensure_mpi_and_hypre() {
    static const bool done = [] {
        ensure_mpi();
        HYPRE_Init();
        return true;
    }();
    (void)done;
}

double* local_data(HYPRE_ParVector v) { return hypre_VectorData(hypre_ParVectorLocalVector(reinterpret_cast<hypre_ParVector*>(v))); }

}  // namespace

struct BoomerAmg::Hypre {
    HYPRE_IJMatrix A = nullptr;
    HYPRE_ParCSRMatrix parA = nullptr;
    HYPRE_IJVector b = nullptr, x = nullptr;
    HYPRE_ParVector parb = nullptr, parx = nullptr;
    HYPRE_Solver amg = nullptr;
    std::vector<HYPRE_Int> ncols;
    std::vector<HYPRE_BigInt> rows, cols;

    explicit Hypre(const CsrPattern& p) {
        const auto n = p.n_rows();
        const auto last = static_cast<HYPRE_BigInt>(n - 1);
        check(HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, last, 0, last, &A), "IJMatrixCreate");
        check(HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR), "IJMatrixSetObjectType");
        const auto ro = p.row_offsets();
        ncols.resize(static_cast<std::size_t>(n));
        rows.resize(static_cast<std::size_t>(n));
        for (label i = 0; i < n; ++i) {
            ncols[static_cast<std::size_t>(i)] = static_cast<HYPRE_Int>(ro[static_cast<std::size_t>(i) + 1] - ro[static_cast<std::size_t>(i)]);
            rows[static_cast<std::size_t>(i)] = static_cast<HYPRE_BigInt>(i);
        }
        cols.assign(p.columns().begin(), p.columns().end());
        check(HYPRE_IJMatrixSetRowSizes(A, ncols.data()), "IJMatrixSetRowSizes");
        check(HYPRE_IJMatrixInitialize(A), "IJMatrixInitialize");
        for (HYPRE_IJVector* v : {&b, &x}) {
            check(HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, last, v), "IJVectorCreate");
            check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "IJVectorSetObjectType");
            check(HYPRE_IJVectorInitialize(*v), "IJVectorInitialize");
            check(HYPRE_IJVectorAssemble(*v), "IJVectorAssemble");
        }
        check(HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&parb)), "IJVectorGetObject");
        check(HYPRE_IJVectorGetObject(x, reinterpret_cast<void**>(&parx)), "IJVectorGetObject");
    }
    ~Hypre() {
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        if (A) HYPRE_IJMatrixDestroy(A);
        if (b) HYPRE_IJVectorDestroy(b);
        if (x) HYPRE_IJVectorDestroy(x);
    }
    Hypre(const Hypre&) = delete;
    Hypre& operator=(const Hypre&) = delete;

    void set_values(std::span<const scalar> v, bool first) {
        check(HYPRE_IJMatrixSetValues(A, static_cast<HYPRE_Int>(rows.size()), ncols.data(), rows.data(), cols.data(), v.data()),
              "IJMatrixSetValues");
        if (first) {
            check(HYPRE_IJMatrixAssemble(A), "IJMatrixAssemble");
            check(HYPRE_IJMatrixGetObject(A, reinterpret_cast<void**>(&parA)), "IJMatrixGetObject");
        }
    }
};

BoomerAmg::BoomerAmg(BoomerAmgSettings settings) : settings_(settings) { ensure_mpi_and_hypre(); }

BoomerAmg::~BoomerAmg() = default;

void BoomerAmg::update(const CsrMatrix& A) {
    ++stats_.updates;
    const auto v = A.values();
    const bool fresh = !h_ || pattern_ != A.shared_pattern();
    if (fresh) {
        h_.reset();
        h_ = std::make_unique<Hypre>(A.pattern());
        pattern_ = A.shared_pattern();
    }
    if (restored_values_.size() == v.size()) {
        // A restart: the hierarchy the uninterrupted run would hold.
        h_->set_values(restored_values_, fresh);
        setup(restored_values_);
        restored_values_.clear();
    } else {
        restored_values_.clear();
        if (fresh) {
            h_->set_values(v, true);
            setup(v);
            return;
        }
    }
    // Rebuild when any coefficient has moved by more than the tolerance relative to itself: a
    // global measure misses the faces where a two-phase pressure matrix changes by the density
    // ratio as the interface passes (a few per cent of the sum, yet a stale hierarchy there took
    // CG from 60 to 360 iterations per solve).
    bool changed = !settings_.cache_hierarchy;
    for (std::size_t i = 0; i < v.size() && !changed; ++i) {
        changed = std::abs(v[i] - setup_values_[i]) > settings_.rebuild_tolerance * std::abs(setup_values_[i]);
    }
    if (changed) {
        h_->set_values(v, false);
        setup(v);
    }
}

void BoomerAmg::setup(std::span<const scalar> values) {
    const auto start = std::chrono::steady_clock::now();
    if (h_->amg) HYPRE_BoomerAMGDestroy(h_->amg);
    check(HYPRE_BoomerAMGCreate(&h_->amg), "BoomerAMGCreate");
    HYPRE_Solver s = h_->amg;
    HYPRE_BoomerAMGSetPrintLevel(s, 0);
    HYPRE_BoomerAMGSetMaxIter(s, 1);  // one V-cycle per application
    HYPRE_BoomerAMGSetTol(s, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(s, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(s, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(s, 4);
    HYPRE_BoomerAMGSetStrongThreshold(s, settings_.strong_threshold);
    HYPRE_BoomerAMGSetMaxCoarseSize(s, static_cast<HYPRE_Int>(settings_.max_coarse_size));
    // l1-Gauss-Seidel forward on the way down, backward on the way up: a symmetric V-cycle (CG
    // needs a symmetric preconditioner); Gaussian elimination on the coarsest level.
    HYPRE_BoomerAMGSetCycleRelaxType(s, 13, 1);
    HYPRE_BoomerAMGSetCycleRelaxType(s, 14, 2);
    HYPRE_BoomerAMGSetCycleRelaxType(s, 9, 3);
    check(HYPRE_BoomerAMGSetup(s, h_->parA, h_->parb, h_->parx), "BoomerAMGSetup");
    setup_values_.assign(values.begin(), values.end());
    stats_.setup_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++stats_.setups;
}

void BoomerAmg::precondition(std::span<const scalar> r, std::span<scalar> w) const {
    std::memcpy(local_data(h_->parb), r.data(), r.size() * sizeof(scalar));
    std::memset(local_data(h_->parx), 0, w.size() * sizeof(scalar));
    check(HYPRE_BoomerAMGSolve(h_->amg, h_->parA, h_->parb, h_->parx), "BoomerAMGSolve");
    std::memcpy(w.data(), local_data(h_->parx), w.size() * sizeof(scalar));
}

}  // namespace froude
