// A stage on a partitioned mesh (ParaView's distributed engine, one piece per
// rank) without seams. Each rank repairs its own piece first; there the faces
// of the cut between pieces are boundary faces and stay, so what needed one of
// them is left. The second phase moves the cut away: the cells within a few
// node rings of it are gathered on rank 0 and repaired there as one mesh,
// whose own boundary lies inside the pieces, where the first phase left
// nothing that needs it.
#ifndef vtkLocalRemeshSeams_h
#define vtkLocalRemeshSeams_h

#include <functional>

class vtkMultiProcessController;
class vtkUnstructuredGrid;

namespace vtkLocalRemeshSeams
{
/// Node rings either side of a cut that the second phase gathers (the
/// SeamRings property's default). On the three deformed cubes of
/// bench/bench_mpi.py one ring already left nothing; two keep a margin
/// for repairs that reach past the star of a node on the cut.
constexpr int kDefaultRings = 2;

/// One serial run of a stage on one mesh, its field data included. `seam` is
/// true for the run on the gathered layer (the only run on rank 0 then).
using StageRun = std::function<bool(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool seam)>;

/// `run` on this rank's piece. With more than one rank: the field data the
/// run wrote reduced across the ranks (every rank gets the whole mesh's
/// figures), and, when `rings` > 0, the second phase. Its output: each
/// piece without the layer, rank 0's with the layer repaired; no ghost
/// cells (they would be stale); the layer's own run as field arrays named
/// Seam*, and DegenerateLeft, DegenerateTypeCountsAfter,
/// TetsBelowThresholdAfter and InvertedTets' After for the mesh after both
/// phases. Returns false on every rank when a run failed on any.
bool RunOnPieces(vtkMultiProcessController* controller, int rings, vtkUnstructuredGrid* input,
  vtkUnstructuredGrid* output, const StageRun& run);

/// For a stage that moves nodes and keeps the cells (Pseudo-Elastic Deform:
/// one solve over all pieces): with more than one rank, `run` on the whole
/// mesh, gathered on rank 0 (the pieces merged by their nodes' coordinates
/// or global ids, ghost cells left to their owners); every rank gets its
/// piece back with its nodes where that run put them, the point array
/// MeshDisplacement (from the piece's input to there) and the run's field
/// data. Not scalable with the mesh (one rank holds it all), but the motion
/// is the serial one, and the cut's nodes move alike on every piece.
bool RunOnWhole(vtkMultiProcessController* controller, vtkUnstructuredGrid* input, vtkUnstructuredGrid* output,
  const StageRun& run);
}

#endif
