# The density the ground station sent a drone (thesis 4.1.2), in an AgentInput.
float64 stamp                        # the time it describes [s]
float64 uniform_weight               # the constant part of φ
Gaussian[] gaussians
