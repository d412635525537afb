function zdot = tyre_forces_eom(t, z, m, J, R, B, C, D, T)
  % Session 3: wheel and quarter car, z = [x; Vx; omega], the handout's slip rule.
  Vx = z(2); omega = z(3); wR = omega*R;
  if Vx == wR
    sx = 0;
  elseif (Vx > 0 && omega < 0) || (Vx < 0 && omega > 0)
    sx = (Vx - wR)/abs(Vx);
  else
    sx = (Vx - wR)/max(abs(Vx), abs(wR));
  end
  fx = -D*sin(C*atan(B*sx));
  zdot = [Vx; fx/m; T/J - (fx*R)/J];
end
