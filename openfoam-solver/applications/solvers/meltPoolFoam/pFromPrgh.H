// The pressure from p_rgh, at the reference pressure where the domain is
// closed.
p == p_rgh + rhoBuoyancy*gh;

if (p_rgh.needReference())
{
    p += dimensionedScalar("p", p.dimensions(), pRefValue - getRefCellValue(p, pRefCell));
    p_rgh = p - rhoBuoyancy*gh;
}
