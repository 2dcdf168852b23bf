// The momentum and pressure equations (UEqn.H, pEqn.H) on the flow region
// (flowRegion.H), with the names they use bound to the region's fields
// within the block; outside the region the velocity and the flux are zero
// (the solid at rest) and the pressure stays. The surface forces are the
// whole mesh's (their curvature needs the lattice), taken onto the region.
{
    const volVectorField regionTangentialForce(flowCells->toRegion(metalSurfaceForces.tangentialForce()));
    const surfaceScalarField regionNormalFaceForce(flowCells->toRegion(metalSurfaceForces.faceForce()));
    const volScalarField regionNuEff(flowCells->toRegion(turbulence->nuEff()()));
    const volScalarField regionAlpha1(flowCells->toRegion(alpha1));
    const volScalarField regionLiquidFraction(flowCells->toRegion(liquidFraction));
    const volScalarField regionRhoBuoyancy(flowCells->toRegion(rhoBuoyancy));
    const surfaceScalarField regionGhf(flowCells->toRegion(ghf));
    const surfaceScalarField regionRhoPhi(flowCells->toRegion(rhoPhi));
    volScalarField regionRho(flowCells->toRegion(rho));
    regionRho.oldTime() == flowCells->toRegion(rho.oldTime());
    volVectorField regionU(flowCells->toRegion(U));
    regionU.oldTime() == flowCells->toRegion(U.oldTime());
    surfaceScalarField regionPhi(flowCells->toRegion(phi));
    regionPhi.oldTime() == flowCells->toRegion(phi.oldTime());
    volScalarField regionP_rgh
    (
        flowCells->toRegion(p_rgh, fixedFluxPressureFvPatchScalarField::typeName)
    );
    flowCells->mesh().setFluxRequired(p_rgh.name());

    {
        const fvMesh& mesh = flowCells->mesh();
        const volVectorField& tangentialForce = regionTangentialForce;
        const surfaceScalarField& normalFaceForce = regionNormalFaceForce;
        const volScalarField& nuEff = regionNuEff;
        const auto viscousStress = [&](const volScalarField& rho, volVectorField& U)
        {
            return
            (
              - fvc::div((rho*nuEff)*dev2(Foam::T(fvc::grad(U))))
              - fvm::laplacian(rho*nuEff, U)
            );
        };
        const volScalarField& alpha1 = regionAlpha1;
        const volScalarField& liquidFraction = regionLiquidFraction;
        const volScalarField& rhoBuoyancy = regionRhoBuoyancy;
        const surfaceScalarField& ghf = regionGhf;
        const surfaceScalarField& rhoPhi = regionRhoPhi;
        const volScalarField& rho = regionRho;
        volVectorField& U = regionU;
        surfaceScalarField& phi = regionPhi;
        volScalarField& p_rgh = regionP_rgh;
        const faceReconstruction& reconstructFaces = flowCells->reconstruction();
        const labelList& pressureReferences = flowCells->referenceCells();

        addProfiling(momentum, "meltPoolFoam::UEqn");
        #include "UEqn.H"
        endProfiling(momentum);

        while (pimple.correct())
        {
            addProfiling(pressure, "meltPoolFoam::pEqn");
            #include "pEqn.H"
        }
    }

    flowCells->toMesh(regionU, U);
    flowCells->holdOutside(U);
    U.correctBoundaryConditions();
    phi = dimensionedScalar(phi.dimensions(), Zero);
    flowCells->toMesh(regionPhi, phi);
    flowCells->pressureToMesh(regionP_rgh, p_rgh);
    #include "pFromPrgh.H"
}
