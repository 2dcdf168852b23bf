#include "createRDeltaT.H"

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject("p_rgh", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

// Before the mixture: a phase's viscosity may depend on it.
Info<< "Reading field T\n" << endl;
volScalarField T
(
    IOobject("T", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading transportProperties (phases, their rho and nu, sigma)\n" << endl;
immiscibleIncompressibleTwoPhaseMixture mixture(U, phi);

volScalarField& alpha1(mixture.alpha1());
volScalarField& alpha2(mixture.alpha2());
const dimensionedScalar& rho1 = mixture.rho1();
const dimensionedScalar& rho2 = mixture.rho2();

volScalarField rho
(
    IOobject("rho", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT),
    alpha1*rho1 + alpha2*rho2
);
rho.oldTime();

surfaceScalarField rhoPhi
(
    IOobject("rhoPhi", runTime.timeName(), mesh),
    fvc::interpolate(rho)*phi
);

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, mixture)
);

#include "readGravitationalAcceleration.H"
#include "readhRef.H"
#include "gh.H"

volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    p_rgh + rho*gh
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, p_rgh, pimple.dict(), pRefCell, pRefValue);

if (p_rgh.needReference())
{
    p += dimensionedScalar("p", p.dimensions(), pRefValue - getRefCellValue(p, pRefCell));
    p_rgh = p - rho*gh;
}

mesh.setFluxRequired(p_rgh.name());
mesh.setFluxRequired(alpha1.name());

// fvc::reconstruct with the mesh's part computed once (UEqn.H, pEqn.H).
const faceReconstruction reconstructFaces(mesh);

// The cells where metal or gas can move, when fvSolution's PIMPLE has a
// flowRegion entry: the flow (metal fraction, momentum, pressure) is then
// solved on them alone (flowRegion.H, alphaEqnOnRegion.H, flowOnRegion.H).
autoPtr<flowRegion> flowCells(flowRegion::New(mesh, pimple.dict()));

surfaceScalarField alphaPhiUn
(
    IOobject("alphaPhiUn", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(phi.dimensions(), Zero)
);

#include "createFvOptions.H"

// What the flow region's equations (flowOnRegion.H) do not take: options
// acting on the whole mesh's fields, a stress other than the laminar one.
if (flowCells.valid())
{
    if (fvOptions.PtrList<fv::option>::size())
    {
        FatalErrorInFunction
            << "flowRegion (fvSolution PIMPLE) with fvOptions: the options act"
            << " on the whole mesh's fields; remove the options or flowRegion"
            << exit(FatalError);
    }
    if (turbulence->type() != "Stokes")
    {
        FatalErrorInFunction
            << "flowRegion (fvSolution PIMPLE) with the momentum transport "
            << turbulence->type() << ": the region's viscous stress is the"
            << " laminar one (Stokes); use simulationType laminar, or remove"
            << " flowRegion" << exit(FatalError);
    }
}

// Thermal physics: properties from the phases' sub-dictionaries of
// transportProperties, so that one material file holds all of a material.

const phaseThermo metalThermo(mixture.phase1Name(), mixture.subDict(mixture.phase1Name()));
const phaseThermo gasThermo(mixture.phase2Name(), mixture.subDict(mixture.phase2Name()));
const meltingModel melting(mixture.subDict(mixture.phase1Name()));

// Liquid fraction of the metal (0 solid, 1 liquid); from T unless given.
volScalarField liquidFraction
(
    IOobject
    (
        "liquidFraction", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
    ),
    melting.liquidFraction(T)
);
liquidFraction.oldTime();

volScalarField rhoCp
(
    IOobject("rhoCp", runTime.timeName(), mesh),
    alpha1*rho1*metalThermo.Cp(T) + alpha2*rho2*gasThermo.Cp(T)
);

// The density in the weight: the metal's with its thermal expansion
// (Boussinesq), so that the melt can convect; rho stays in the inertia.
// TEqn.H sets it from the new temperature.
volScalarField rhoBuoyancy(IOobject("rhoBuoyancy", runTime.timeName(), mesh), rho);

volScalarField kappa
(
    IOobject("kappa", runTime.timeName(), mesh),
    alpha1*metalThermo.kappa(T) + alpha2*gasThermo.kappa(T)
);

// Empty when the case has no constant/heatSourceProperties.
autoPtr<heatSourceModel> laser(heatSourceModel::New(mesh));

// The absorbed laser power, for the energy-balance function object.
uniformDimensionedScalarField laserAbsorbedPower
(
    IOobject("laserAbsorbedPower", runTime.timeName(), mesh),
    dimensionedScalar(dimPower, Zero)
);

volScalarField laserPowerDensity
(
    IOobject("laserPowerDensity", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimPower/dimVolume, Zero),
    calculatedFvPatchScalarField::typeName
);

// Forces and heat losses of the metal surface, from constant/surfaceProperties
// (none without it). The surface tension is the metal's sigma(T) of the
// material file, applied by metalSurfaceForces: the mixture's own (the `sigma`
// entry of transportProperties, required by interFoam's interface
// properties) must be 0, or it would be counted twice.
if (mixture.isDict("sigma") || mixture.get<scalar>("sigma") != 0)
{
    FatalIOErrorInFunction(mixture)
        << "Entry 'sigma' of " << mixture.name() << " must be 0: meltPoolFoam"
        << " takes the surface tension from the metal's surfaceTension entry,"
        << " selected by the forces of constant/surfaceProperties"
        << exit(FatalIOError);
}
const IOdictionary surfaceProperties
(
    IOobject("surfaceProperties", runTime.constant(), mesh, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE),
    dictionary()
);
// The one weight that spreads the forces, the losses and the laser over the
// diffuse interface.
const interfaceWeight metalSurface(alpha1, rho1, rho2);
surfaceForces metalSurfaceForces
(
    surfaceProperties, mixture.subDict(mixture.phase1Name()),
    metalSurface, mixture, T, liquidFraction, reconstructFaces
);
surfaceHeatLosses surfaceLoss(surfaceProperties, mixture.subDict(mixture.phase1Name()), metalSurface);
// The conservative clean-up of the keyhole's residue, if fvSolution's alpha
// dictionary asks for it (gatherResidue.H, residueGathering.H).
autoPtr<residueGathering> residueGatherer;
{
    const dictionary& alphaControls = mesh.solverDict(alpha1.name());
    if (alphaControls.lookupOrDefault<Switch>("gatherResidue", false))
    {
        residueGatherer.reset
        (
            new residueGathering
            (
                mesh, melting, alphaControls.lookupOrDefault<label>("residueReach", 10)
            )
        );
    }
}
