#include "flowRegion.H"
#include "cellNeighbours.H"
#include "fvm.H"
#include "fvc.H"
#include "fixedGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"
#include "wallPolyPatch.H"

namespace
{

// A metal fraction above this, with no liquid, is metal at rest.
constexpr Foam::scalar restingMetal = 1 - 1e-3;

// Orders cells by height, highest first, then by x and y, lowest first.
bool before(const Foam::vector& a, const Foam::vector& b)
{
    if (a.z() != b.z()) return a.z() > b.z();
    if (a.x() != b.x()) return a.x() < b.x();
    return a.y() < b.y();
}

Foam::label firstWallPatch(const Foam::fvMesh& mesh)
{
    for (const Foam::polyPatch& pp : mesh.boundaryMesh())
    {
        if (Foam::isA<Foam::wallPolyPatch>(pp))
        {
            return pp.index();
        }
    }
    FatalErrorInFunction
        << "flowRegion (fvSolution PIMPLE): the mesh of " << mesh.time().path()
        << " has no wall patch to take the region's exposed faces. Give the"
        << " mesh a wall (the studies' blockMeshDict has four), or remove"
        << " flowRegion to solve the pressure on the whole mesh"
        << Foam::exit(Foam::FatalError);
    return -1;
}

} // End anonymous namespace


Foam::flowRegion::flowRegion(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    margin_(dict.lookupOrDefault<label>("margin", 3)),
    rebuildInterval_(dict.lookupOrDefault<label>("rebuildInterval", 100)),
    wallPatch_(firstWallPatch(mesh)),
    inner_(mesh.nCells(), false),
    inRegion_(mesh.nCells(), false),
    builtAtTimeIndex_(-1)
{
    if (margin_ < 1 || rebuildInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "flowRegion: margin " << margin_ << " and rebuildInterval "
            << rebuildInterval_ << " must both be at least 1 (face layers of"
            << " solid around the moving cells; steps between rebuilds)"
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::flowRegion> Foam::flowRegion::New
(
    const fvMesh& mesh,
    const dictionary& pimpleDict
)
{
    if (!pimpleDict.isDict("flowRegion"))
    {
        return autoPtr<flowRegion>();
    }
    return autoPtr<flowRegion>(new flowRegion(mesh, pimpleDict.subDict("flowRegion")));
}


Foam::boolList Foam::flowRegion::movingCells
(
    const volScalarField& alpha1,
    const volScalarField& liquidFraction
)
{
    boolList moving(alpha1.size());
    forAll(moving, celli)
    {
        moving[celli] = alpha1[celli] < restingMetal || liquidFraction[celli] > 0;
    }
    return moving;
}


void Foam::flowRegion::update
(
    const volScalarField& alpha1,
    const volScalarField& liquidFraction
)
{
    const boolList moving(movingCells(alpha1, liquidFraction));

    bool outgrown = false;
    forAll(moving, celli)
    {
        if (moving[celli] && !inner_[celli])
        {
            outgrown = true;
            break;
        }
    }
    reduce(outgrown, orOp<bool>());

    const label sinceBuilt = mesh_.time().timeIndex() - builtAtTimeIndex_;
    if (outgrown || !subset_.valid() || sinceBuilt >= rebuildInterval_)
    {
        build(moving);
    }
}


void Foam::flowRegion::build(const boolList& moving)
{
    inRegion_ = moving;
    for (label layer = 0; layer < margin_; ++layer)
    {
        const boolList beside(besideSet(mesh_, inRegion_));
        forAll(inRegion_, celli)
        {
            inRegion_[celli] = inRegion_[celli] || beside[celli];
        }
    }

    boolList outside(inRegion_.size());
    forAll(outside, celli)
    {
        outside[celli] = !inRegion_[celli];
    }
    const boolList besideOutside(besideSet(mesh_, outside));
    forAll(inner_, celli)
    {
        inner_[celli] = inRegion_[celli] && !besideOutside[celli];
    }

    subset_.reset(new fvMeshSubset(mesh_));
    subset_->setCellSubset(bitSet(inRegion_), wallPatch_, true);

    // The subset's mesh reads the case's schemes (it is registered under
    // the mesh's own name, so they are system/fvSchemes).
    fvMesh& region = subset_->subMesh();
    region.fvSchemes::readOpt() = IOobject::MUST_READ;
    region.fvSchemes::read();
    region.fvSolution::readOpt() = IOobject::MUST_READ;
    region.fvSolution::read();

    referenceCells_ = partReferences();
    builtAtTimeIndex_ = mesh_.time().timeIndex();

    const label nRegion = returnReduce(subset_->cellMap().size(), sumOp<label>());
    const label nMesh = returnReduce(mesh_.nCells(), sumOp<label>());
    Info<< "Flow region at t = " << mesh_.time().timeName() << ": " << nRegion
        << " cells of " << nMesh << " (" << 100.0*nRegion/nMesh << " %), "
        << returnReduce(referenceCells_.size(), sumOp<label>()) << " part(s)"
        << endl;
}


Foam::labelList Foam::flowRegion::partReferences() const
{
    label nParts = 0;
    const labelList part(connectedParts(mesh_, inRegion_, nParts));
    const vectorField& centres = mesh_.cellCentres();

    const vector none(GREAT, GREAT, -GREAT);
    List<vector> highest(nParts, none);
    forAll(part, celli)
    {
        if (part[celli] >= 0 && before(centres[celli], highest[part[celli]]))
        {
            highest[part[celli]] = centres[celli];
        }
    }
    Pstream::listCombineGather
    (
        highest,
        [](vector& a, const vector& b) { if (before(b, a)) a = b; }
    );
    Pstream::listCombineScatter(highest);

    labelList baseToRegion(mesh_.nCells(), -1);
    const labelList& cellMap = subset_->cellMap();
    forAll(cellMap, regionCelli)
    {
        baseToRegion[cellMap[regionCelli]] = regionCelli;
    }

    DynamicList<label> references(nParts);
    forAll(part, celli)
    {
        if (part[celli] >= 0 && centres[celli] == highest[part[celli]])
        {
            references.append(baseToRegion[celli]);
        }
    }
    return labelList(std::move(references));
}


Foam::tmp<Foam::surfaceScalarField> Foam::flowRegion::solvePressure
(
    volScalarField& p,
    const surfaceScalarField& mobility,
    const surfaceScalarField& phiHbyA,
    const dictionary& solverControls
) const
{
    const fvMesh& region = subset_->subMesh();
    const labelList& cellMap = subset_->cellMap();
    const labelList& faceMap = subset_->faceMap();
    const labelList& patchMap = subset_->patchMap();
    const label nInternal = region.nInternalFaces();

    if (p.boundaryField()[wallPatch_].fixesValue())
    {
        FatalErrorInFunction
            << "flowRegion: " << p.name() << " is fixed on patch "
            << mesh_.boundaryMesh()[wallPatch_].name() << " of "
            << mesh_.time().path() << ", the first wall, which takes the"
            << " region's exposed faces (walls: no flux). Make that patch's "
            << p.name() << " a flux condition (fixedFluxPressure) or remove"
            << " flowRegion from fvSolution's PIMPLE" << exit(FatalError);
    }

    // The mesh's face of a region's boundary face on its own patch, or -1
    // where the region exposes an internal face or uncouples a coupled one
    // (a wall of the region).
    const auto basePatchFace = [&](const label regionPatchi, const label i) -> label
    {
        const label basePatchi = patchMap[regionPatchi];
        if (basePatchi < 0)
        {
            return -1;
        }
        const polyPatch& basePatch = mesh_.boundaryMesh()[basePatchi];
        const label local =
            faceMap[region.boundary()[regionPatchi].start() + i] - basePatch.start();
        return (local >= 0 && local < basePatch.size()) ? local : -1;
    };

    wordList patchTypes(region.boundary().size());
    forAll(patchTypes, patchi)
    {
        const label basePatchi = patchMap[patchi];
        if (region.boundary()[patchi].coupled())
        {
            patchTypes[patchi] = calculatedFvPatchScalarField::typeName;
        }
        else if (basePatchi >= 0 && p.boundaryField()[basePatchi].fixesValue())
        {
            patchTypes[patchi] = fixedValueFvPatchScalarField::typeName;
        }
        else
        {
            patchTypes[patchi] = fixedGradientFvPatchScalarField::typeName;
        }
    }

    volScalarField regionP
    (
        IOobject(p.name(), mesh_.time().timeName(), region, IOobject::NO_READ, IOobject::NO_WRITE, false),
        region,
        p.dimensions(),
        patchTypes
    );
    regionP.primitiveFieldRef() = scalarField(p.primitiveField(), cellMap);

    surfaceScalarField regionMobility
    (
        IOobject(mobility.name(), mesh_.time().timeName(), region, IOobject::NO_READ, IOobject::NO_WRITE, false),
        region,
        dimensionedScalar(mobility.dimensions(), Zero)
    );
    surfaceScalarField regionPhiHbyA
    (
        IOobject(phiHbyA.name(), mesh_.time().timeName(), region, IOobject::NO_READ, IOobject::NO_WRITE, false),
        region,
        dimensionedScalar(phiHbyA.dimensions(), Zero)
    );
    for (label facei = 0; facei < nInternal; ++facei)
    {
        regionMobility[facei] = mobility[faceMap[facei]];
        regionPhiHbyA[facei] = phiHbyA[faceMap[facei]];
    }

    forAll(region.boundary(), patchi)
    {
        const label basePatchi = patchMap[patchi];
        fvPatchScalarField& regionPatchP = regionP.boundaryFieldRef()[patchi];
        fvsPatchScalarField& regionPatchMobility = regionMobility.boundaryFieldRef()[patchi];
        fvsPatchScalarField& regionPatchPhi = regionPhiHbyA.boundaryFieldRef()[patchi];
        const bool fixedGradient = isA<fixedGradientFvPatchScalarField>(regionPatchP);
        const scalarField baseGradient
        (
            fixedGradient && basePatchi >= 0
          ? p.boundaryField()[basePatchi].snGrad()
          : tmp<scalarField>::New()
        );

        forAll(regionPatchP, i)
        {
            const label local = basePatchFace(patchi, i);
            if (local >= 0)
            {
                regionPatchMobility[i] = mobility.boundaryField()[basePatchi][local];
                regionPatchPhi[i] = phiHbyA.boundaryField()[basePatchi][local];
                if (fixedGradient)
                {
                    refCast<fixedGradientFvPatchScalarField>(regionPatchP).gradient()[i] =
                        baseGradient[local];
                }
                else if (!regionPatchP.coupled())
                {
                    regionPatchP[i] = p.boundaryField()[basePatchi][local];
                }
            }
            else if (fixedGradient)
            {
                refCast<fixedGradientFvPatchScalarField>(regionPatchP).gradient()[i] = 0;
            }
        }
    }
    regionP.correctBoundaryConditions();

    region.setFluxRequired(regionP.name());
    fvScalarMatrix pEqn
    (
        fvm::laplacian(regionMobility, regionP) == fvc::div(regionPhiHbyA)
    );
    for (const label celli : referenceCells_)
    {
        pEqn.setReference(celli, regionP[celli], true);
    }
    pEqn.solve(solverControls);

    forAll(cellMap, celli)
    {
        p[cellMap[celli]] = regionP[celli];
    }
    p.correctBoundaryConditions();

    tmp<surfaceScalarField> tflux
    (
        new surfaceScalarField(IOobject("pressureFlux", mesh_.time().timeName(), mesh_), phiHbyA)
    );
    surfaceScalarField& flux = tflux.ref();
    const surfaceScalarField regionFlux(pEqn.flux());
    for (label facei = 0; facei < nInternal; ++facei)
    {
        flux[faceMap[facei]] = regionFlux[facei];
    }
    forAll(region.boundary(), patchi)
    {
        forAll(region.boundary()[patchi], i)
        {
            const label local = basePatchFace(patchi, i);
            if (local >= 0)
            {
                flux.boundaryFieldRef()[patchMap[patchi]][local] =
                    regionFlux.boundaryField()[patchi][i];
            }
        }
    }
    return tflux;
}


void Foam::flowRegion::holdOutside(volVectorField& U) const
{
    forAll(inRegion_, celli)
    {
        if (!inRegion_[celli])
        {
            U[celli] = Zero;
        }
    }
}
