import sys; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from events import *
d=get(sys.argv[1]); t=d['t']; legs_=sys.argv[2].split(',') if len(sys.argv)>2 else ['LF','RF']
geo={'F':dict(att=(0.125,0.040,-0.036),L=(0.0957,0.0848,0.035),j=('shoulder','elbow','wrist')),
     'H':dict(att=(-0.125,0.045,-0.020),L=(0.1042,0.111,0.065),j=('hip','knee','ankle'))}
sp=np.cos(np.radians(12))
for leg in legs_:
    g=geo[leg[1]]; ax,ay,az=g['att']; ay=ay if leg[0]=='L' else -ay
    p=d['torso_pitch']; r=d['torso_roll']
    # pitch + nose down (about +y), roll + lowers right side (about +x): z of an offset point
    zsh=d['torso_z']-ax*np.sin(p)+ay*np.sin(r)*np.cos(p)+az*np.cos(p)*np.cos(r)
    th=np.cumsum([d['%s_%s_angle'%(leg,j)] for j in g['j']],axis=0)
    h=sum(L*np.cos(th[k]+p) for k,L in enumerate(g['L']))*sp   # segment angle to vertical includes torso pitch
    z=d[leg+'_foot_z']
    ev=[e for e in liftoffs(d,leg) if not e[2]]
    R=[]
    for i,j,s in ev:
        k=i+np.argmax(z[i:j])
        R.append([(z[k]-z[i-1])*1e3,(zsh[k]-zsh[i-1])*1e3,-(h[k]-h[i-1])*1e3,(z[j]-z[k])*1e3,(zsh[j]-zsh[k])*1e3,-(h[j]-h[k])*1e3,p[i-1],p[k],p[j],(t[j]-t[i])])
    R=np.array(R)
    print('%s %d swings: lift->top: dz_foot %.1f mm = d_shoulder %.1f + leg shortening %.1f ; top->touchdown: dz_foot %.1f = d_shoulder %.1f + shortening %.1f ; pitch liftoff %.3f top %.3f td %.3f ; dur %.3f'%((leg,len(R))+tuple(R.mean(0))))
