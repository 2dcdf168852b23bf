/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::uniformGrid

Description
    The cells of a uniform Cartesian mesh as an n0 x n1 x n2 lattice, for
    the models that work along grid lines (the height-function curvature,
    the laser's beam columns). Such a mesh is what blockMesh and the
    bridge's voxelise write: one block of cells (any number of blockMesh
    blocks with the same spacing per direction) filling its bounding box.

    Constructed from a mesh, it checks that the mesh is one (every cell an
    axis-aligned box of 6 faces and 8 points, one size per direction, all
    of them filling the bounding box) and stops otherwise with a FatalError
    that names the entry that needs the grid and what to use instead. It
    also finds what lies beyond each side from the patch types there:
    symmetry planes are mirrored, cyclics wrapped, anything else is held
    (the boundary cell's value). Decomposed, gather() gives each rank the
    field on its own cells and on the cells within a reach of them (per
    direction, across processor boundaries, wrapped or mirrored as the
    sides say), exchanged with the ranks that hold them (PstreamBuffers),
    so that a rank can evaluate the grid lines through its cells and the
    result does not depend on the decomposition. Only what a rank's
    stencils read travels, not the whole field: a gather of the whole
    field to every rank costs each rank the whole mesh's traffic and
    memory at every step, however many ranks share the work.

\*---------------------------------------------------------------------------*/

#ifndef uniformGrid_H
#define uniformGrid_H

#include "fvMesh.H"
#include "FixedList.H"

#include <array>
#include <map>

namespace Foam
{

class uniformGrid
{
public:

    // What lies beyond a side of the grid.
    enum class side { hold, mirror, periodic };

private:

    FixedList<label, 3> n_;         // cells per direction
    FixedList<scalar, 3> h_;        // spacing per direction
    FixedList<bool, 3> active_;     // not empty
    FixedList<side, 6> side_;       // 2 d + 0 at the minimum, + 1 at the maximum
    labelList gridIndex_;           // of every local cell
    // Every rank's cells lie in its box: (lo, hi) per direction, the
    // indices lo[d] <= i[d] <= hi[d] (lo > hi: a rank without cells).
    List<FixedList<label, 6>> boxes_;

    // What gather() exchanges for one reach: per rank, the local cells
    // sent to it and the grid indices of the cells received from it.
    struct exchange
    {
        labelListList send;
        labelListList receive;
    };
    mutable std::map<std::array<label, 3>, exchange> exchanges_;

    // Whether cell (i, j, k) lies within reach of rank proc's cells.
    bool within(const FixedList<label, 3>& c, const label proc, const FixedList<label, 3>& reach) const;

    const exchange& exchangeFor(const FixedList<label, 3>& reach) const;

public:

    // `entry` names the entry that needs the grid, e.g. "'curvature
    // heightFunction' in <file>"; `instead` is what the message suggests.
    uniformGrid(const fvMesh& mesh, const string& entry, const string& instead);

    label n(const direction d) const { return n_[d]; }
    scalar h(const direction d) const { return h_[d]; }
    bool active(const direction d) const { return active_[d]; }
    side beyond(const direction d, const bool atMax) const { return side_[2*d + atMax]; }

    // Number of cells of the whole grid.
    label size() const { return n_[0]*n_[1]*n_[2]; }

    // Grid index of every cell of this rank.
    const labelList& gridIndex() const { return gridIndex_; }

    // Index i along d brought into the grid by what lies beyond the side.
    label wrap(const label i, const direction d) const;

    // Grid index of (i, j, k), any of them possibly outside the grid.
    label index(const label i, const label j, const label k) const
    {
        return wrap(i, 0) + n_[0]*(wrap(j, 1) + n_[1]*wrap(k, 2));
    }

    FixedList<label, 3> ijk(const label g) const;

    // The indices along d of the cells within `reach` of this rank's,
    // brought into the grid, each once.
    labelList around(const direction d, const label reach) const;

    // Grid indices of the cells within reach (per direction) of this
    // rank's cells, its own included, each once.
    labelList cellsAround(const FixedList<label, 3>& reach) const;

    // A field of the whole grid that holds, on this rank, the values of
    // its own cells and of the cells within reach of them (per direction;
    // n(d) or more: the whole grid line), and zero elsewhere. Collective:
    // every rank calls it with the same reach.
    scalarField gather(const scalarField& local, const FixedList<label, 3>& reach) const;

    // The same reach in every direction.
    static FixedList<label, 3> reach(const label cells) { return FixedList<label, 3>(cells); }
};

} // End namespace Foam

#endif
