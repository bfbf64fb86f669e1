#include "Motion/AlgebraicMultigrid.h"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <mpi.h>

#include <cstdlib>
#include <mutex>
#include <vector>

namespace localremesh
{
namespace
{
// hypre works on communicators. A ParaView client, a pvpython script or a
// solver without MPI has none: MPI is started once, as a singleton, and ended
// at exit. Where the program started MPI itself (pvbatch, an MPI solver) it is
// left alone, and each rank uses its own MPI_COMM_SELF.
void StartHypre()
{
  static std::once_flag once;
  std::call_once(once, [] {
    int started = 0;
    MPI_Initialized(&started);
    if (!started)
    {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
      std::atexit([] {
        int ended = 0;
        MPI_Finalized(&ended);
        if (!ended)
        {
          MPI_Finalize();
        }
      });
    }
    HYPRE_Init();
  });
}

double* Data(HYPRE_ParVector v)
{
  return hypre_VectorData(hypre_ParVectorLocalVector(reinterpret_cast<hypre_ParVector*>(v)));
}
}

struct AlgebraicMultigrid::Hypre
{
  HYPRE_IJMatrix Matrix = nullptr;
  HYPRE_IJVector Rhs = nullptr, Solution = nullptr;
  HYPRE_ParCSRMatrix A = nullptr;
  HYPRE_ParVector B = nullptr, X = nullptr;
  HYPRE_Solver Solver = nullptr;
  Eigen::ComputationInfo Info = Eigen::InvalidInput;
  int Rows = 0;

  ~Hypre()
  {
    if (Solver)
      HYPRE_BoomerAMGDestroy(Solver);
    if (Rhs)
      HYPRE_IJVectorDestroy(Rhs);
    if (Solution)
      HYPRE_IJVectorDestroy(Solution);
    if (Matrix)
      HYPRE_IJMatrixDestroy(Matrix);
  }
};

AlgebraicMultigrid::AlgebraicMultigrid() = default;
AlgebraicMultigrid::~AlgebraicMultigrid() = default;

void AlgebraicMultigrid::compute(const Matrix& A)
{
  StartHypre();
  State = std::make_unique<Hypre>();
  Hypre& h = *State;
  const int n = static_cast<int>(A.rows());
  h.Rows = n;
  if (n == 0 || n % 3 != 0)
  {
    return;
  }
  // the matrix is symmetric: its compressed columns are its rows
  std::vector<HYPRE_Int> sizes(n), rows(n);
  const int* outer = A.outerIndexPtr();
  for (int r = 0; r < n; ++r)
  {
    rows[r] = r;
    sizes[r] = outer[r + 1] - outer[r];
  }
  HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &h.Matrix);
  HYPRE_IJMatrixSetObjectType(h.Matrix, HYPRE_PARCSR);
  HYPRE_IJMatrixSetRowSizes(h.Matrix, sizes.data());
  HYPRE_IJMatrixInitialize(h.Matrix);
  HYPRE_IJMatrixSetValues(h.Matrix, n, sizes.data(), rows.data(), A.innerIndexPtr(), A.valuePtr());
  HYPRE_IJMatrixAssemble(h.Matrix);
  HYPRE_IJMatrixGetObject(h.Matrix, reinterpret_cast<void**>(&h.A));
  for (HYPRE_IJVector* v : { &h.Rhs, &h.Solution })
  {
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, v);
    HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(*v);
    HYPRE_IJVectorAssemble(*v);
  }
  HYPRE_IJVectorGetObject(h.Rhs, reinterpret_cast<void**>(&h.B));
  HYPRE_IJVectorGetObject(h.Solution, reinterpret_cast<void**>(&h.X));

  HYPRE_BoomerAMGCreate(&h.Solver);
  HYPRE_BoomerAMGSetPrintLevel(h.Solver, 0);
  HYPRE_BoomerAMGSetNumFunctions(h.Solver, 3); // unknowns interleaved by node
  HYPRE_BoomerAMGSetNodal(h.Solver, 4);        // nodal coarsening (row-sum norm of the 3x3 blocks)
  HYPRE_BoomerAMGSetCoarsenType(h.Solver, 10); // HMIS
  HYPRE_BoomerAMGSetInterpType(h.Solver, 6);   // extended+i
  HYPRE_BoomerAMGSetPMaxElmts(h.Solver, 4);
  HYPRE_BoomerAMGSetStrongThreshold(h.Solver, 0.5);
  HYPRE_BoomerAMGSetAggNumLevels(h.Solver, 1);
  // Chebyshev smoothing: symmetric, as CG needs, and at 384k tets 35% faster a
  // solve than l1 Gauss-Seidel for one more iteration in 20
  HYPRE_BoomerAMGSetRelaxType(h.Solver, 16); // l1 symmetric Gauss-Seidel: a symmetric cycle for CG
  HYPRE_BoomerAMGSetMaxIter(h.Solver, 1);
  HYPRE_BoomerAMGSetTol(h.Solver, 0.0);
  if (HYPRE_BoomerAMGSetup(h.Solver, h.A, h.B, h.X) != 0)
  {
    HYPRE_ClearAllErrors();
    return;
  }
  h.Info = Eigen::Success;
}

Eigen::ComputationInfo AlgebraicMultigrid::info() const
{
  return State ? State->Info : Eigen::InvalidInput;
}

Eigen::VectorXd AlgebraicMultigrid::solve(const Eigen::VectorXd& r) const
{
  Hypre& h = *State;
  Eigen::Map<Eigen::VectorXd>(Data(h.B), h.Rows) = r;
  Eigen::Map<Eigen::VectorXd> x(Data(h.X), h.Rows);
  x.setZero();
  HYPRE_BoomerAMGSolve(h.Solver, h.A, h.B, h.X);
  return x;
}
} // namespace localremesh
