# One component of a density φ (voroswarm density::Gaussian): weight · exp(−½ (q − μ)ᵀ Σ⁻¹ (q − μ)).
geometry_msgs/Point mean             # μ, world ENU, z unused [m]
float64 covariance_xx                # Σ, row by row [m²]
float64 covariance_xy
float64 covariance_yx
float64 covariance_yy
float64 weight
