/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::interfaceCurvatures::smoothedAlpha

Description
    kappa = -div(n) of the metal fraction smoothed by alphaSmoothingPasses
    passes of face-to-cell averaging (each a diffusion over a quarter of a
    cell spacing squared per direction; after N passes the smoothing length
    is sqrt(N)/2 cells), as curvature from a convolved volume fraction is
    much smoother than from the raw one (Williams, Kothe and Puckett 1998;
    Lafaurie et al., J. Comput. Phys. 113 (1994) 134). It is then averaged
    along the interface curvatureSmoothingPasses times, each cell with its
    neighbours weighted by |grad alpha|, which filters the grid-scale noise
    that drives spurious currents and extends the interface's curvature
    across its width. Both trade resolution of curvature (features a few
    smoothing lengths across) for accuracy. Works on any mesh.

        curvature                   smoothedAlpha;
        alphaSmoothingPasses        24;
        curvatureSmoothingPasses    8;

    On the static-droplet case (20 cells per radius) it leaves spurious
    currents of 0.02 m/s that grow, after 0.3 ms, to 0.2-0.9 m/s: its
    curvature error (largest at 45 degrees to the mesh) feeds back on the
    shape. heightFunction does not (see that case).

\*---------------------------------------------------------------------------*/

#ifndef smoothedAlphaCurvature_H
#define smoothedAlphaCurvature_H

#include "interfaceCurvature.H"

namespace Foam
{
namespace interfaceCurvatures
{

class smoothedAlpha
:
    public interfaceCurvature
{
    const label alphaSmoothingPasses_;
    const label curvatureSmoothingPasses_;

public:

    TypeName("smoothedAlpha");

    explicit smoothedAlpha(const dictionary& dict);

    // With the passes given (the height function's fallback).
    smoothedAlpha(const label alphaPasses, const label curvaturePasses);

    tmp<volScalarField> curvature
    (
        const volScalarField& alpha,
        const dimensionedScalar& deltaN
    ) const override;
};

} // End namespace interfaceCurvatures
} // End namespace Foam

#endif
