#include "cellNeighbours.H"
#include "syncTools.H"

Foam::boolList Foam::besideSet(const fvMesh& mesh, const boolList& set)
{
    boolList beside(mesh.nCells(), false);
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    forAll(neighbour, facei)
    {
        beside[owner[facei]] = beside[owner[facei]] || set[neighbour[facei]];
        beside[neighbour[facei]] = beside[neighbour[facei]] || set[owner[facei]];
    }
    boolList across;
    syncTools::swapBoundaryCellList(mesh, set, across);
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                const label celli = pp.faceCells()[i];
                beside[celli] = beside[celli] || across[pp.start() + i - mesh.nInternalFaces()];
            }
        }
    }
    return beside;
}
