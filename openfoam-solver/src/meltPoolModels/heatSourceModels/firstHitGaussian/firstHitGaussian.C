#include "firstHitGaussian.H"
#include "addToRunTimeSelectionTable.H"
#include "UIndirectList.H"

namespace Foam
{
namespace heatSourceModels
{
    defineTypeNameAndDebug(firstHitGaussian, 0);
    addToRunTimeSelectionTable(heatSourceModel, firstHitGaussian, dictionary);
}
}


Foam::heatSourceModels::firstHitGaussian::firstHitGaussian
(
    const word& type,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    gaussianBeam(type, dict, mesh),
    grid_(mesh, "'heatSource " + type + "' in " + dict.name(), "'heatSource surfaceGaussian'"),
    shadow_(grid_, direction_, coeffs_, "direction")
{}


Foam::tmp<Foam::scalarField>
Foam::heatSourceModels::firstHitGaussian::surfaceShare
(
    const interfaceWeight& surface
) const
{
    // Each rank marches the whole columns through its cells (their metal
    // indicator gathered across processor boundaries): the share of its
    // column's power that each cell takes, over the cell's length along
    // the beam.
    const scalarField W
    (
        grid_.gather
        (
            min(max(surface.indicator()().primitiveField(), scalar(0)), scalar(1)),
            shadow_.reach()
        )
    );
    const scalarField share(shadow_.reaching(W)*W/grid_.h(shadow_.axis()));
    return tmp<scalarField>::New(UIndirectList<scalar>(share, grid_.gridIndex())());
}
