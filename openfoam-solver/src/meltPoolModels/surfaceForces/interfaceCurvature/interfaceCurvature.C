#include "interfaceCurvature.H"
#include "fvMesh.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
    defineTypeNameAndDebug(interfaceCurvature, 0);
    defineRunTimeSelectionTable(interfaceCurvature, dictionary);
}


Foam::autoPtr<Foam::interfaceCurvature> Foam::interfaceCurvature::New
(
    const dictionary& dict
)
{
    const word type(dict.lookupOrDefault<word>("curvature", "smoothedAlpha"));
    Info<< "Interface curvature: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, "curvature", type, *dictionaryConstructorTablePtr_)
            << exit(FatalIOError);
    }
    return autoPtr<interfaceCurvature>(cstrIter()(dict));
}


Foam::tmp<Foam::volScalarField> Foam::interfaceCurvature::zeroCurvature
(
    const fvMesh& mesh
)
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject("curvature", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(dimless/dimLength, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
}
