/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::heatSourceModels::gaussianBeam

Description
    What the Gaussian lasers share: the beam's 1/e^2 radius w and direction
    d from the model's coefficients, and the weight
        exp(-2 r^2 / w^2) s,
    r the distance from the beam axis and s [1/m] the model's share of the
    beam for each cell (where the beam meets the metal surface). A model
    supplies s; heatSourceModel normalises the weight to absorptivity times
    the beam power.

        <model>Coeffs               // or, without it, at the top level
        {
            radius      50e-6;      // 1/e^2 radius [m]
            direction   (0 0 -1);   // beam propagation direction (default)
        }

\*---------------------------------------------------------------------------*/

#ifndef gaussianBeam_H
#define gaussianBeam_H

#include "heatSourceModel.H"

namespace Foam
{
namespace heatSourceModels
{

class gaussianBeam
:
    public heatSourceModel
{
protected:

    const scalar radius_;
    const vector direction_;

    // The share s [1/m] of every cell.
    virtual tmp<scalarField> surfaceShare(const interfaceWeight& surface) const = 0;

    tmp<volScalarField::Internal> weight
    (
        const interfaceWeight& surface,
        const point& centre
    ) const override;

public:

    gaussianBeam(const word& type, const dictionary& dict, const fvMesh& mesh);

    scalar radius() const override { return radius_; }
};

} // End namespace heatSourceModels
} // End namespace Foam

#endif
