/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::absorptionModels::constant

Description
    A fixed absorptivity: the metal keeps `absorptivity` (0 to 1) of the
    beam's power, whatever the surface it meets. The case's dictionary
    cites where the value comes from.

        absorption      constant;
        absorptivity    0.35;

\*---------------------------------------------------------------------------*/

#ifndef constantAbsorption_H
#define constantAbsorption_H

#include "absorptionModel.H"

namespace Foam
{
namespace absorptionModels
{

class constant
:
    public absorptionModel
{
    const scalar absorptivity_;

public:

    TypeName("constant");

    explicit constant(const dictionary& dict);

    scalar absorbedFraction() const override { return absorptivity_; }
};

} // End namespace absorptionModels
} // End namespace Foam

#endif
