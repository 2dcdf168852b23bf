/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::cartesianGrid

Description
    The cells of a Cartesian lattice mesh as an n0 x n1 x n2 lattice, for
    the models that work along grid lines (the height-function curvature,
    the laser's beam columns). Such a mesh is what blockMesh and the
    bridge's voxelise write: blocks of axis-aligned cells filling their
    bounding box, the cells of a direction in rows on one list of node
    coordinates (the tensor product of three lists), of one size or graded
    (the bridge grades z: uniform cells where metal can melt, move or
    land, coarser ones below and above). What a lattice is, how its cells
    are numbered, sized, wrapped and found from their boxes, is the
    bridge's surface_bridge::CellLattice (surface-bridge/include/
    surface_bridge/cell_lattice.hpp), the one definition for the bridge
    that writes the mesh and this class that reads it; this class adds
    what the mesh and the ranks bring.

    Constructed from a mesh, it checks that the mesh is one (every cell an
    axis-aligned box of 6 faces and 8 points spanning one interval of
    each direction's nodes, all of them filling the bounding box) and
    stops otherwise with a FatalError that names the entry that needs the
    grid and what to use instead. width() gives a cell's size along a
    direction and uniformAround() whether the cells within a reach of one
    have its size (a stencil that assumes uniform spacing asks it). It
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

#ifndef cartesianGrid_H
#define cartesianGrid_H

#include "fvMesh.H"
#include "FixedList.H"

#include "surface_bridge/cell_lattice.hpp"

#include <array>
#include <map>

namespace Foam
{

class cartesianGrid
{
    surface_bridge::CellLattice lattice_;
    FixedList<bool, 3> active_;     // not empty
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

    // From the boxes of this rank's cells (axisAlignedBoxes).
    cartesianGrid
    (
        const fvMesh& mesh,
        const std::vector<surface_bridge::Box>& cellBoxes,
        const string& entry,
        const string& instead
    );

    // gridIndex_ and boxes_, stopping unless the cells fill the lattice.
    void indexCells
    (
        const std::vector<surface_bridge::Box>& cellBoxes,
        const string& entry,
        const string& instead
    );

    // Whether cell (i, j, k) lies within reach of rank proc's cells.
    bool within(const FixedList<label, 3>& c, const label proc, const FixedList<label, 3>& reach) const;

    const exchange& exchangeFor(const FixedList<label, 3>& reach) const;

    bool periodicBeyond(const direction d, const bool atMax) const
    {
        return lattice_.beyond(d, atMax) == surface_bridge::Beyond::periodic;
    }

public:

    // `entry` names the entry that needs the grid, e.g. "'curvature
    // heightFunction' in <file>"; `instead` is what the message suggests.
    cartesianGrid(const fvMesh& mesh, const string& entry, const string& instead);

    label n(const direction d) const { return label(lattice_.cells(d)); }
    // The size along d of the cells of index i along d.
    scalar width(const direction d, const label i) const { return lattice_.width(d, i); }
    // Whether the cells within reach of cell c (in every direction, as
    // wrap() brings them into the grid) have c's size along each
    // direction: where they do, a stencil of uniform spacing holds.
    bool uniformAround(const FixedList<label, 3>& c, const label reach) const
    {
        return lattice_.uniformAround({{c[0], c[1], c[2]}}, reach);
    }
    bool active(const direction d) const { return active_[d]; }

    // Number of cells of the whole grid.
    label size() const { return n(0)*n(1)*n(2); }

    // Grid index of every cell of this rank.
    const labelList& gridIndex() const { return gridIndex_; }

    // Index i along d brought into the grid by what lies beyond the side.
    label wrap(const label i, const direction d) const { return label(lattice_.wrap(i, d)); }

    // Grid index of (i, j, k), any of them possibly outside the grid.
    label index(const label i, const label j, const label k) const
    {
        return label(lattice_.cellIndex(lattice_.wrap(i, 0), lattice_.wrap(j, 1), lattice_.wrap(k, 2)));
    }

    FixedList<label, 3> ijk(const label g) const
    {
        const std::array<surface_bridge::CellLattice::Index, 3> c(lattice_.cellOf(g));
        return FixedList<label, 3>({label(c[0]), label(c[1]), label(c[2])});
    }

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
