# One box a drone's detector found in its camera's image (voroswarm perception::Detection).
float64 center_u                     # from the image's top-left corner [px]
float64 center_v                     # [px]
float64 width                        # [px]
float64 height                       # [px]
float64 score                        # the detector's confidence, in [0, 1]
float64 stamp                        # capture time [s]
