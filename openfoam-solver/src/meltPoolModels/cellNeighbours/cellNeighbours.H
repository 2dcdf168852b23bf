/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Description
    What a cell's face neighbours hold, on this processor through the
    internal faces and across processor and cyclic patches through the
    values swapped there (syncTools), so that a decomposed run sees the
    neighbours a serial one does.

\*---------------------------------------------------------------------------*/

#ifndef cellNeighbours_H
#define cellNeighbours_H

#include "fvMesh.H"

namespace Foam
{

// The cells that have a face neighbour in `set` (one flag per cell).
boolList besideSet(const fvMesh& mesh, const boolList& set);

}

#endif
