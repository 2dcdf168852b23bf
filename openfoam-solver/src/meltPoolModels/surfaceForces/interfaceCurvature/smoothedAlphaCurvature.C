#include "smoothedAlphaCurvature.H"
#include "fvcGrad.H"
#include "fvcDiv.H"
#include "fvcAverage.H"
#include "surfaceInterpolate.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace interfaceCurvatures
{
    defineTypeNameAndDebug(smoothedAlpha, 0);
    addToRunTimeSelectionTable(interfaceCurvature, smoothedAlpha, dictionary);
}
}


Foam::interfaceCurvatures::smoothedAlpha::smoothedAlpha
(
    const label alphaPasses,
    const label curvaturePasses
)
:
    alphaSmoothingPasses_(alphaPasses),
    curvatureSmoothingPasses_(curvaturePasses)
{}


Foam::interfaceCurvatures::smoothedAlpha::smoothedAlpha(const dictionary& dict)
:
    smoothedAlpha
    (
        dict.get<label>("alphaSmoothingPasses"),
        dict.get<label>("curvatureSmoothingPasses")
    )
{
    if (alphaSmoothingPasses_ < 0 || curvatureSmoothingPasses_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "alphaSmoothingPasses and curvatureSmoothingPasses must be >= 0"
            << exit(FatalIOError);
    }
}


Foam::tmp<Foam::volScalarField>
Foam::interfaceCurvatures::smoothedAlpha::curvature
(
    const volScalarField& alpha,
    const dimensionedScalar& deltaN
) const
{
    const fvMesh& mesh = alpha.mesh();

    // With the metal fraction's boundary conditions, re-evaluated after
    // every pass, so that a boundary does not hold the unsmoothed values.
    volScalarField smoothAlpha("smoothAlpha", alpha);
    for (label pass = 0; pass < alphaSmoothingPasses_; ++pass)
    {
        smoothAlpha = fvc::average(fvc::interpolate(smoothAlpha));
        smoothAlpha.correctBoundaryConditions();
    }
    const surfaceVectorField gradAlphaf(fvc::interpolate(fvc::grad(smoothAlpha)));

    tmp<volScalarField> tkappa(zeroCurvature(mesh));
    volScalarField& kappa = tkappa.ref();
    kappa.primitiveFieldRef() =
        -fvc::div((gradAlphaf/(mag(gradAlphaf) + deltaN)) & mesh.Sf())().primitiveField();
    kappa.correctBoundaryConditions();

    if (curvatureSmoothingPasses_ > 0)
    {
        const volScalarField weight(mag(fvc::grad(alpha)));
        const scalarField weightSum
        (
            fvc::average(fvc::interpolate(weight))().primitiveField() + VSMALL
        );
        for (label pass = 0; pass < curvatureSmoothingPasses_; ++pass)
        {
            kappa.primitiveFieldRef() =
                fvc::average(fvc::interpolate(weight*kappa))().primitiveField()/weightSum;
            kappa.correctBoundaryConditions();
        }
    }
    return tkappa;
}
